#pragma once
// Which magnetic declination turns compass headings into true ones (issue 15): the one given
// (`--declination`), else the World Magnetic Model's at the log's first GPS fix (or its
// latitude_deg/longitude_deg metadata) on the log's date, else none (headings stay magnetic).
// The choice and where it came from go into summary.json.
#include <optional>
#include <string>
#include <vector>

#include "geo/geomagnetic_model.hpp"
#include "geo/georeference.hpp"

namespace divenav {

struct DeclinationChoice {
  double declination_deg = 0.0;
  std::string source;  // "given", "wmm2025", "none"
  std::string detail;  // e.g. "wmm2025 at 52.6291, 1.2923 on 2026.96 (processing date)"
  std::optional<SiteField> model_field;  // the model's field at the site (for disturbance tests)
  std::vector<std::string> warnings;
};

struct DeclinationRequest {
  std::optional<double> given_deg;
  std::optional<LatLon> site;
  std::optional<std::string> date_text;  // the log's "date" metadata
  bool has_magnetometer = true;
};

[[nodiscard]] DeclinationChoice choose_declination(const DeclinationRequest& request);

}  // namespace divenav
