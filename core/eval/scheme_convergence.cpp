#include "eval/scheme_convergence.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "attitude/strapdown.hpp"
#include "geo/earth_model.hpp"

namespace divenav {

StrapdownTrack integrate_circle(const CircularMotion& motion, double step_s, double duration_s,
                                const StrapdownSettings& settings) {
  const double gravity = normal_gravity_mps2(settings.latitude_deg, settings.height_m);
  const CircleSamples samples = sample_circle(motion, step_s, duration_s, gravity);
  const auto attitude =
      integrate_rates(samples.t_s, samples.gyro_radps, motion.device_to_enu(0.0),
                      {StrapdownScheme::quaternion, SampleTiming::interval_mean, true});
  return integrate_strapdown(samples.t_s, attitude, samples.specific_force_mps2,
                             motion.velocity_mps(0.0), motion.position_m(0.0), settings);
}

SchemeConvergence measure_convergence(const CircularMotion& motion,
                                      const std::vector<double>& steps_s, double duration_s,
                                      const StrapdownSettings& settings) {
  SchemeConvergence result;
  result.scheme = settings.scheme;
  std::vector<double> position_errors;
  std::vector<double> velocity_errors;
  for (const double step : steps_s) {
    const StrapdownTrack track = integrate_circle(motion, step, duration_s, settings);
    ConvergenceSample sample{step, 0.0, 0.0};
    for (std::size_t i = 0; i < track.t_s.size(); ++i) {
      const double t = track.t_s[i];
      sample.position_error_m =
          std::max(sample.position_error_m, (track.position_m[i] - motion.position_m(t)).norm());
      sample.velocity_error_mps = std::max(sample.velocity_error_mps,
                                           (track.velocity_mps[i] - motion.velocity_mps(t)).norm());
    }
    result.samples.push_back(sample);
    position_errors.push_back(sample.position_error_m);
    velocity_errors.push_back(sample.velocity_error_mps);
  }
  result.position_order = fitted_order(steps_s, position_errors);
  result.velocity_order = fitted_order(steps_s, velocity_errors);
  return result;
}

double fitted_order(const std::vector<double>& steps, const std::vector<double>& errors) {
  if (steps.size() != errors.size() || steps.size() < 2) {
    throw std::invalid_argument("fitted_order needs two or more (step, error) pairs");
  }
  double mean_x = 0.0, mean_y = 0.0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!(steps[i] > 0.0) || !(errors[i] > 0.0)) {
      throw std::invalid_argument("fitted_order needs positive steps and errors");
    }
    mean_x += std::log(steps[i]);
    mean_y += std::log(errors[i]);
  }
  mean_x /= static_cast<double>(steps.size());
  mean_y /= static_cast<double>(steps.size());
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double dx = std::log(steps[i]) - mean_x;
    sxy += dx * (std::log(errors[i]) - mean_y);
    sxx += dx * dx;
  }
  if (sxx == 0.0) throw std::invalid_argument("fitted_order needs at least two different steps");
  return sxy / sxx;
}

}  // namespace divenav
