#include "geo/site_declination.hpp"

#include <cstdio>
#include <stdexcept>

namespace divenav {
namespace {

// The model's field at the site on the log's date (or today's); the reason when there is none.
std::optional<SiteField> model_at_site(const DeclinationRequest& request, std::string& detail,
                                       std::vector<std::string>& warnings) {
  std::optional<double> year;
  std::string when = "log date";
  if (request.date_text) {
    year = decimal_year_from_text(*request.date_text);
    if (!year)
      warnings.push_back("metadata 'date' is not a date (YYYY-MM-DD or a decimal year): '" +
                         *request.date_text + "'");
  }
  if (!year) {
    year = current_decimal_year();
    when = "processing date; the log has no date";
  }
  try {
    SiteField field = site_field(request.site->lat_deg, request.site->lon_deg, 0.0, *year);
    char text[200];
    std::snprintf(text, sizeof text, "%s at %.5f, %.5f on %.2f (%s)", field.model.c_str(),
                  request.site->lat_deg, request.site->lon_deg, *year, when.c_str());
    detail = text;
    if (field.outside_validity)
      warnings.push_back("magnetic model used outside its validity: " + detail);
    return field;
  } catch (const std::runtime_error& e) {
    detail = e.what();
    return std::nullopt;
  }
}

}  // namespace

DeclinationChoice choose_declination(const DeclinationRequest& request) {
  DeclinationChoice out;
  std::string model_detail = "no position (no GPS fix, no latitude_deg/longitude_deg metadata)";
  std::vector<std::string> model_warnings;
  if (request.site) out.model_field = model_at_site(request, model_detail, model_warnings);
  if (request.given_deg) {
    out.declination_deg = *request.given_deg;
    out.source = "given";
    out.detail = "--declination";
    return out;
  }
  out.warnings = model_warnings;
  if (out.model_field) {
    out.declination_deg = out.model_field->field.declination_deg;
    out.source = out.model_field->model;
    out.detail = model_detail;
    return out;
  }
  out.source = "none";
  out.detail = model_detail + ": headings are magnetic";
  if (request.has_magnetometer)
    out.warnings.push_back("magnetic declination unknown: " + out.detail);
  return out;
}

}  // namespace divenav
