#include "eval/circle_noise_experiment.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "attitude/strapdown.hpp"
#include "geo/earth_model.hpp"
#include "math/rotation.hpp"
#include "position/drift_model.hpp"
#include "position/strapdown_integrator.hpp"

namespace divenav {
namespace {

// Adds white noise of the given densities to perfect circle samples (per-sample σ = N/√h).
CircleSamples noisy_samples(const CircleSamples& perfect, double accel_density, double gyro_density,
                            double step_s, std::mt19937_64& random) {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double accel_sigma = accel_density / std::sqrt(step_s);
  const double gyro_sigma = deg_to_rad(gyro_density) / std::sqrt(step_s);
  CircleSamples noisy = perfect;
  for (std::size_t k = 0; k < noisy.t_s.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      noisy.specific_force_mps2[k][a] += accel_sigma * unit(random);
      noisy.gyro_radps[k][a] += gyro_sigma * unit(random);
    }
  }
  return noisy;
}

void check(const CircleNoiseSettings& s) {
  if (!(s.step_s > 0.0) || !(s.duration_s > s.step_s) || s.runs < 1 || s.curve_points < 1) {
    throw std::invalid_argument(
        "circle noise experiment needs step > 0, duration > step, runs ≥ 1");
  }
}

}  // namespace

double circle_theory_rms_error_m(double accel_density, double gyro_density, double gravity_mps2,
                                 double t_s) {
  const double accel = position_sigma_from_accel_noise_m(accel_density, t_s);
  const double tilt = position_sigma_from_tilt_walk_m(gravity_mps2, deg_to_rad(gyro_density), t_s);
  return std::sqrt(3.0 * accel * accel + 2.0 * tilt * tilt);
}

std::vector<CircleNoiseRegime> simulate_circle_noise(const CircleNoiseSettings& settings) {
  check(settings);
  const double gravity = normal_gravity_mps2(settings.latitude_deg);
  const double a = settings.accel_noise_density_mps2_per_sqrt_hz;
  const double g = settings.gyro_noise_density_dps_per_sqrt_hz;
  std::vector<CircleNoiseRegime> regimes{{"none", 0.0, 0.0, {}, {}, {}, {}},
                                         {"accelerometer", a, 0.0, {}, {}, {}, {}},
                                         {"gyroscope", 0.0, g, {}, {}, {}, {}},
                                         {"both", a, g, {}, {}, {}, {}}};
  const CircleSamples perfect =
      sample_circle(settings.motion, settings.step_s, settings.duration_s, gravity);
  const std::size_t n = perfect.t_s.size() - 1;
  std::vector<std::size_t> record;
  for (int p = 1; p <= settings.curve_points; ++p) {
    record.push_back(
        static_cast<std::size_t>(std::llround(static_cast<double>(n) * p / settings.curve_points)));
  }
  StrapdownSettings strapdown{settings.scheme, settings.latitude_deg, 0.0};
  std::mt19937_64 random(settings.seed);
  for (auto& regime : regimes) {
    std::vector<double> sum_squares(record.size(), 0.0);
    const int runs = regime.name == "none" ? 1 : settings.runs;  // noiseless: one run is exact
    for (int run = 0; run < runs; ++run) {
      const CircleSamples samples =
          noisy_samples(perfect, regime.accel_noise_density_mps2_per_sqrt_hz,
                        regime.gyro_noise_density_dps_per_sqrt_hz, settings.step_s, random);
      const auto attitude =
          integrate_rates(samples.t_s, samples.gyro_radps, settings.motion.device_to_enu(0.0),
                          {StrapdownScheme::quaternion, SampleTiming::interval_mean, true});
      const auto track = integrate_strapdown(samples.t_s, attitude, samples.specific_force_mps2,
                                             settings.motion.velocity_mps(0.0),
                                             settings.motion.position_m(0.0), strapdown);
      for (std::size_t i = 0; i < record.size(); ++i) {
        const std::size_t k = record[i];
        const double error =
            (track.position_m[k] - settings.motion.position_m(track.t_s[k])).norm();
        sum_squares[i] += error * error;
        if (run == 0) regime.example_track_m.push_back(track.position_m[k]);
      }
    }
    for (std::size_t i = 0; i < record.size(); ++i) {
      const double t = perfect.t_s[record[i]];
      regime.t_s.push_back(t);
      regime.rms_error_m.push_back(std::sqrt(sum_squares[i] / runs));
      regime.theory_rms_error_m.push_back(
          circle_theory_rms_error_m(regime.accel_noise_density_mps2_per_sqrt_hz,
                                    regime.gyro_noise_density_dps_per_sqrt_hz, gravity, t));
    }
  }
  return regimes;
}

}  // namespace divenav
