#pragma once
// The seed's §4.1 experiment (its Figure 9): the circular motion of eval/circular_motion.hpp
// dead-reckoned by full strapdown (gyro-integrated attitude, then velocity and position) under
// four noise regimes — none, accelerometer white noise only, gyro white noise only, both — to
// show which sensor's noise dominates the position error. Monte Carlo RMS error against the
// closed forms of position/drift_model.hpp.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "eval/circular_motion.hpp"
#include "position/integration_scheme.hpp"

namespace divenav {

struct CircleNoiseSettings {
  CircularMotion motion;  // normalised units: r = 1 m, ω = 1 rad/s
  double step_s = 0.01;
  double duration_s = 60.0;
  int runs = 100;
  std::uint64_t seed = 3;
  int curve_points = 60;
  double latitude_deg = 45.0;
  IntegrationScheme scheme = IntegrationScheme::second_order;
  // Defaults: the seed's ε = 10⁻³ m s⁻² Hz⁻½ (about 100 µg/√Hz, a good MEMS accelerometer) and
  // 0.01 °/s/√Hz (0.6 °/√h), a typical consumer MEMS gyro (datasheets give 0.007-0.015).
  double accel_noise_density_mps2_per_sqrt_hz = 1e-3;
  double gyro_noise_density_dps_per_sqrt_hz = 0.01;
};

struct CircleNoiseRegime {
  std::string name;  // "none", "accelerometer", "gyroscope", "both"
  double accel_noise_density_mps2_per_sqrt_hz = 0.0;
  double gyro_noise_density_dps_per_sqrt_hz = 0.0;
  std::vector<double> t_s;
  std::vector<double> rms_error_m;               // Monte Carlo RMS of |X − X_true|
  std::vector<double> theory_rms_error_m;        // closed form (scheme error not included)
  std::vector<Eigen::Vector3d> example_track_m;  // run 0, at t_s
};

// The four regimes in the order above. Throws std::invalid_argument for bad settings.
[[nodiscard]] std::vector<CircleNoiseRegime> simulate_circle_noise(
    const CircleNoiseSettings& settings);

// The closed-form 3-D RMS error: accelerometer 3 ε² t³/3 plus, for the gyro, gravity leaking
// through the tilt walk on both horizontal axes, 2 g² N² t⁵/20. Leaves out the heading walk's
// effect on the centripetal acceleration, smaller by (rω²/g)² (1 % of the variance here).
[[nodiscard]] double circle_theory_rms_error_m(double accel_noise_density_mps2_per_sqrt_hz,
                                               double gyro_noise_density_dps_per_sqrt_hz,
                                               double gravity_mps2, double t_s);

}  // namespace divenav
