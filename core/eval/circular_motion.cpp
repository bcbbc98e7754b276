#include "eval/circular_motion.hpp"

#include <cmath>

namespace divenav {

Eigen::Vector3d CircularMotion::position_m(double t_s) const {
  const double angle = rate_radps * t_s;
  return {radius_m * std::cos(angle), radius_m * std::sin(angle), 0.0};
}

Eigen::Vector3d CircularMotion::velocity_mps(double t_s) const {
  const double angle = rate_radps * t_s;
  const double speed = radius_m * rate_radps;
  return {-speed * std::sin(angle), speed * std::cos(angle), 0.0};
}

Eigen::Quaterniond CircularMotion::device_to_enu(double t_s) const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rate_radps * t_s, Eigen::Vector3d::UnitZ()));
}

Eigen::Vector3d CircularMotion::specific_force_mps2(double gravity_mps2) const {
  return {-radius_m * rate_radps * rate_radps, 0.0, gravity_mps2};
}

CircleSamples sample_circle(const CircularMotion& motion, double step_s, double duration_s,
                            double gravity_mps2) {
  CircleSamples samples;
  // Rounding, not truncation, so that e.g. 10 s / 0.1 s gives exactly 100 steps.
  const auto steps = static_cast<std::size_t>(std::llround(duration_s / step_s));
  for (std::size_t k = 0; k <= steps; ++k) {
    samples.t_s.push_back(static_cast<double>(k) * step_s);
    samples.specific_force_mps2.push_back(motion.specific_force_mps2(gravity_mps2));
    samples.gyro_radps.push_back(motion.gyro_radps());
  }
  return samples;
}

}  // namespace divenav
