#pragma once
// Strapdown dead reckoning of velocity and position from specific force and attitude (seed
// eqs. 2-3): world acceleration A = C·f − g ẑ, where C rotates device vectors into ENU and the
// accelerometer reads +g up at rest (docs/conventions.md). Gravity is GeographicLib's normal
// gravity at the site. Earth rate and Coriolis terms are left out: at diver speeds (< 2 m/s)
// they are below 3·10⁻⁴ m/s², far under the accelerometer errors this is used with.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "math/sample_timing.hpp"
#include "position/integration_scheme.hpp"

namespace divenav {

struct StrapdownSettings {
  IntegrationScheme scheme = IntegrationScheme::second_order;
  double latitude_deg = 45.0;  // site latitude, for normal gravity
  double height_m = 0.0;       // site height above the ellipsoid (sea level ≈ 0)
};

struct StrapdownTrack {
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> position_m;    // ENU, per sample
  std::vector<Eigen::Vector3d> velocity_mps;  // ENU, per sample
};

// One row per sample; sample 0 holds the initial state. Rows whose specific force is missing
// (NaN, multi-rate logs) reuse the last valid one; repeated timestamps (dt = 0) repeat the state.
// Throws std::invalid_argument when the lengths differ, a time goes backwards or sample 0 has
// no specific force.
[[nodiscard]] StrapdownTrack integrate_strapdown(
    const std::vector<double>& t_s, const std::vector<Eigen::Quaterniond>& device_to_enu,
    const std::vector<Eigen::Vector3d>& specific_force_mps2,
    const Eigen::Vector3d& initial_velocity_mps, const Eigen::Vector3d& initial_position_m,
    const StrapdownSettings& settings = {});

}  // namespace divenav
