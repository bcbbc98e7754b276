#include "attitude/strapdown.hpp"

#include <cmath>

#include "math/rotation.hpp"

namespace divenav {

Eigen::Matrix3d woodman_rotation_update(const Eigen::Matrix3d& device_to_enu,
                                        const Eigen::Vector3d& rate_radps, double dt_s) {
  const Eigen::Vector3d angle = rate_radps * dt_s;
  const double sigma = angle.norm();
  const Eigen::Matrix3d b = skew(angle);
  double sin_term = 1.0;
  double cos_term = 0.5;
  if (sigma > 1e-4) {
    sin_term = std::sin(sigma) / sigma;
    cos_term = (1.0 - std::cos(sigma)) / (sigma * sigma);
  } else {
    // Taylor series: exact to rounding below 1e-4 rad (next terms are σ⁴/120, σ⁴/720).
    const double s2 = sigma * sigma;
    sin_term = 1.0 - s2 / 6.0;
    cos_term = 0.5 - s2 / 24.0;
  }
  return device_to_enu * (Eigen::Matrix3d::Identity() + sin_term * b + cos_term * b * b);
}

Eigen::Quaterniond quaternion_exponential_update(const Eigen::Quaterniond& device_to_enu,
                                                 const Eigen::Vector3d& rate_radps, double dt_s) {
  return (device_to_enu * exp_rotation(rate_radps * dt_s)).normalized();
}

namespace {

Eigen::Vector3d step_rate(const std::vector<Eigen::Vector3d>& rate, std::size_t i,
                          SampleTiming timing) {
  return timing == SampleTiming::interval_mean ? rate[i] : 0.5 * (rate[i - 1] + rate[i]);
}

// One Newton step towards the nearest rotation: C ← C·(3I − CᵀC)/2.
Eigen::Matrix3d reorthonormalised(const Eigen::Matrix3d& c) {
  return 0.5 * c * (3.0 * Eigen::Matrix3d::Identity() - c.transpose() * c);
}

}  // namespace

std::vector<Eigen::Quaterniond> integrate_rates(const std::vector<double>& t_s,
                                                const std::vector<Eigen::Vector3d>& rate_radps,
                                                const Eigen::Quaterniond& initial,
                                                const RotationStrapdownSettings& settings) {
  std::vector<Eigen::Quaterniond> out;
  out.reserve(t_s.size());
  if (t_s.empty()) return out;
  out.push_back(initial.normalized());
  Eigen::Matrix3d matrix = initial.normalized().toRotationMatrix();
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    const double dt_s = t_s[i] - t_s[i - 1];
    if (settings.scheme == StrapdownScheme::quaternion && !settings.coning) {
      out.push_back(
          quaternion_exponential_update(out.back(), step_rate(rate_radps, i, settings.timing), dt_s));
    } else if (settings.scheme == StrapdownScheme::quaternion) {
      // Body rates act on the device side: q(t+h) = q(t) ⊗ exp(Δθ) (seed App. B).
      out.push_back(
          (out.back() * rotation_increment(rate_radps[i - 1], rate_radps[i], dt_s, settings.timing))
              .normalized());
    } else {
      const Eigen::Vector3d rate = step_rate(rate_radps, i, settings.timing);
      matrix = reorthonormalised(woodman_rotation_update(matrix, rate, dt_s));
      out.emplace_back(matrix);
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> held_rates(const std::vector<Eigen::Vector3d>& rate_radps) {
  std::vector<Eigen::Vector3d> held(rate_radps.size(), Eigen::Vector3d::Zero());
  std::size_t first = 0;
  while (first < rate_radps.size() && rate_radps[first].hasNaN()) ++first;
  if (first == rate_radps.size()) return held;
  Eigen::Vector3d last = rate_radps[first];
  for (std::size_t i = 0; i < rate_radps.size(); ++i) {
    if (!rate_radps[i].hasNaN()) last = rate_radps[i];
    held[i] = last;
  }
  return held;
}

}  // namespace divenav
