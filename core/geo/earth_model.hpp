#pragma once
// The physical constants of a dive site: gravity from GeographicLib's WGS84 normal gravity (not a
// literal 9.81), the geomagnetic field from declination/inclination/intensity, water density.
#include <Eigen/Core>

namespace divenav {

// The conventional standard gravity (CGPM 1901): only for nominal bounds that must not depend on
// the site (a rest test's tolerance), never for navigation, which takes normal_gravity_mps2.
inline constexpr double kStandardGravity_mps2 = 9.80665;

// Magnitude of normal gravity (m/s²) at geodetic latitude `lat_deg` and height `height_m`.
[[nodiscard]] double normal_gravity_mps2(double lat_deg, double height_m = 0.0);

struct MagneticField {
  double declination_deg = 0.0;  // east of true north positive
  double inclination_deg = 60.0;  // dip, positive downward (northern hemisphere)
  double intensity_uT = 50.0;
};

// The field vector in East-North-Up (µT).
[[nodiscard]] Eigen::Vector3d field_enu_uT(const MagneticField& field);

enum class Water { sea, fresh };
// Density used to turn pressure into depth: 1025 kg/m³ for sea water (EN 13319), 1000 fresh.
[[nodiscard]] double water_density_kgpm3(Water water);

}  // namespace divenav
