#include "geo/geomagnetic_model.hpp"

#include <GeographicLib/MagneticModel.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "io/resource_path.hpp"

namespace divenav {
namespace {

bool holds_model(const std::filesystem::path& dir, const std::string& name) {
  std::error_code error;
  return std::filesystem::is_regular_file(dir / (name + ".wmm"), error) &&
         std::filesystem::is_regular_file(dir / (name + ".wmm.cof"), error);
}

double days_in_year(int year) {
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return leap ? 366.0 : 365.0;
}

double decimal_year(int year, unsigned month, unsigned day) {
  const std::chrono::year_month_day date{std::chrono::year{year}, std::chrono::month{month},
                                         std::chrono::day{day}};
  const std::chrono::year_month_day first{std::chrono::year{year}, std::chrono::January,
                                          std::chrono::day{1}};
  const auto days = (std::chrono::sys_days{date} - std::chrono::sys_days{first}).count();
  return year + static_cast<double>(days) / days_in_year(year);
}

}  // namespace

std::vector<std::filesystem::path> magnetic_model_search_path() {
#ifdef DIVENAV_SOURCE_MAGNETIC_DIR
  return resource_search_path("DIVENAV_MAGNETIC_DIR", "magnetic", DIVENAV_SOURCE_MAGNETIC_DIR);
#else
  return resource_search_path("DIVENAV_MAGNETIC_DIR", "magnetic", nullptr);
#endif
}

std::optional<std::filesystem::path> find_magnetic_model(const std::string& name) {
  for (const auto& dir : magnetic_model_search_path()) {
    if (holds_model(dir, name)) return dir;
  }
  return std::nullopt;
}

SiteField site_field(double lat_deg, double lon_deg, double height_m, double year,
                     const std::string& name) {
  const auto dir = find_magnetic_model(name);
  if (!dir) {
    std::string searched;
    for (const auto& d : magnetic_model_search_path())
      searched += (searched.empty() ? "" : ", ") + d.string();
    throw std::runtime_error("magnetic model '" + name + "' not found (searched: " + searched +
                             "; set DIVENAV_MAGNETIC_DIR)");
  }
  try {
    const GeographicLib::MagneticModel model(name, dir->string());
    double east_nT = 0.0, north_nT = 0.0, up_nT = 0.0;
    model(year, lat_deg, lon_deg, height_m, east_nT, north_nT, up_nT);
    double horizontal = 0.0, total = 0.0, declination = 0.0, inclination = 0.0;
    GeographicLib::MagneticModel::FieldComponents(east_nT, north_nT, up_nT, horizontal, total,
                                                  declination, inclination);
    SiteField out;
    out.field = {declination, inclination, total / 1000.0};
    out.decimal_year = year;
    out.model = name;
    out.directory = *dir;
    out.outside_validity = year < model.MinTime() || year > model.MaxTime();
    return out;
  } catch (const GeographicLib::GeographicErr& e) {
    throw std::runtime_error("magnetic model '" + name + "' in " + dir->string() + ": " + e.what());
  }
}

std::optional<double> decimal_year_from_text(const std::string& text) {
  int year = 0;
  unsigned month = 0, day = 0;
  if (std::sscanf(text.c_str(), "%d-%u-%u", &year, &month, &day) == 3) {
    const std::chrono::year_month_day date{std::chrono::year{year}, std::chrono::month{month},
                                           std::chrono::day{day}};
    if (!date.ok()) return std::nullopt;
    return decimal_year(year, month, day);
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(value > 1900.0 && value < 2200.0))
    return std::nullopt;
  return value;
}

double current_decimal_year() {
  const auto today = std::chrono::floor<std::chrono::days>(std::chrono::system_clock::now());
  const std::chrono::year_month_day date{today};
  return decimal_year(static_cast<int>(date.year()), static_cast<unsigned>(date.month()),
                      static_cast<unsigned>(date.day()));
}

}  // namespace divenav
