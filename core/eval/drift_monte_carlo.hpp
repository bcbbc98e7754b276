#pragma once
// Monte Carlo runs of the seed's drift analysis (§4.2, App. A) and of its gyro extension
// (§4.2.4): the simulations that check the closed forms in position/drift_model.hpp. Fixed seeds
// make every run repeatable.
#include <cstdint>
#include <vector>

#include "position/drift_model.hpp"
#include "position/integration_scheme.hpp"

namespace divenav {

// --- Accelerometer white noise through the integration scheme, three axes, from rest.
struct AccelDriftSettings {
  double noise_density_mps2_per_sqrt_hz = 1e-3;  // ε
  double duration_s = 3600.0;
  double rate_hz = 10.0;  // sample rate of the simulated accelerometer
  int runs = 1000;
  std::uint64_t seed = 1;
  int curve_points = 100;  // evenly spaced instants at which statistics are kept
  IntegrationScheme scheme = IntegrationScheme::first_order;
};

struct AccelDriftPoint {
  double t_s = 0.0;
  std::size_t steps = 0;
  double sigma_1d_m = 0.0;  // RMS of one axis' error, pooled over the three axes
  double mean_3d_m = 0.0;   // mean error magnitude
  double std_3d_m = 0.0;    // standard deviation of the error magnitude
};

// Throws std::invalid_argument for non-positive duration, rate, runs or curve points.
[[nodiscard]] std::vector<AccelDriftPoint> simulate_accel_drift(const AccelDriftSettings& settings);

// --- A diver swimming a straight line at constant speed, dead-reckoned with a gyro-integrated
// heading (white rate noise, a random constant bias per run, optional bias random walk).
struct HeadingDriftSettings {
  double speed_mps = 0.5;
  GyroErrorModel gyro{0.01, 0.01, 0.0};
  double duration_s = 3600.0;
  double rate_hz = 10.0;
  int runs = 1000;
  std::uint64_t seed = 2;
  int curve_points = 100;
};

struct HeadingDriftPoint {
  double t_s = 0.0;
  double heading_sigma_deg = 0.0;    // RMS heading error
  double cross_track_sigma_m = 0.0;  // RMS cross-track error
  double along_track_mean_m = 0.0;   // mean along-track error (negative: short)
  double along_track_sigma_m = 0.0;  // standard deviation of the along-track error
};

[[nodiscard]] std::vector<HeadingDriftPoint> simulate_heading_drift(
    const HeadingDriftSettings& settings);

}  // namespace divenav
