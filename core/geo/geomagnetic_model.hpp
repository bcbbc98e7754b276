#pragma once
// The geomagnetic field at a dive site from the World Magnetic Model 2025 (NOAA/BGS, public
// domain), evaluated by GeographicLib's MagneticModel. The coefficients ship in GeographicLib's
// format (resources/magnetic/wmm2025.wmm + .cof, written by scripts/make_wmm2025.sh) and are
// found at run time: $DIVENAV_MAGNETIC_DIR, then <prefix>/share/divenav/magnetic next to the
// installed executable, then the source tree's resources/magnetic (for the build tree).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geo/earth_model.hpp"

namespace divenav {

inline constexpr const char* kMagneticModelName = "wmm2025";

// The directories searched, in order (those that do not exist included).
[[nodiscard]] std::vector<std::filesystem::path> magnetic_model_search_path();
// The first directory of the search path holding `<name>.wmm` and `<name>.wmm.cof`.
[[nodiscard]] std::optional<std::filesystem::path> find_magnetic_model(
    const std::string& name = kMagneticModelName);

struct SiteField {
  MagneticField field;  // declination, inclination (dip), total intensity
  double decimal_year = 0.0;
  std::string model;  // e.g. "wmm2025"
  std::filesystem::path directory;
  bool outside_validity = false;  // the date lies outside the model's validity (extrapolated)
};

// The model's field at geodetic latitude/longitude (deg), height above the ellipsoid (m) and
// date (decimal year). Throws std::runtime_error when the model cannot be found or read.
[[nodiscard]] SiteField site_field(double lat_deg, double lon_deg, double height_m,
                                   double decimal_year,
                                   const std::string& name = kMagneticModelName);

// The date of a log for the model: metadata "date" as a decimal year (2026.5) or an ISO date
// (2026-07-02...); nullopt when absent or unreadable.
[[nodiscard]] std::optional<double> decimal_year_from_text(const std::string& text);
// Today (UTC) as a decimal year.
[[nodiscard]] double current_decimal_year();

}  // namespace divenav
