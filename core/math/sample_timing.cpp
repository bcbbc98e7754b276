#include "math/sample_timing.hpp"

#include <stdexcept>
#include <string>

#include "math/rotation.hpp"

namespace divenav {

std::string_view sample_timing_name(SampleTiming timing) {
  return timing == SampleTiming::interval_mean ? "interval-mean" : "instantaneous";
}

SampleTiming parse_sample_timing(std::string_view text) {
  if (text == "interval-mean") return SampleTiming::interval_mean;
  if (text == "instantaneous") return SampleTiming::instantaneous;
  throw std::invalid_argument("unknown sample timing '" + std::string(text) +
                              "' (interval-mean or instantaneous)");
}

Eigen::Quaterniond rotation_increment(const Eigen::Vector3d& rate_start_radps,
                                      const Eigen::Vector3d& rate_end_radps, double dt_s,
                                      SampleTiming timing) {
  const Eigen::Vector3d coning = dt_s * dt_s / 12.0 * rate_start_radps.cross(rate_end_radps);
  const Eigen::Vector3d mean_rate = timing == SampleTiming::interval_mean
                                        ? rate_end_radps
                                        : 0.5 * (rate_start_radps + rate_end_radps);
  return exp_rotation(dt_s * mean_rate + coning);
}

Eigen::Vector3d mean_world_force(const Eigen::Quaterniond& attitude_start,
                                 const Eigen::Quaterniond& attitude_end,
                                 const Eigen::Vector3d& force_start_mps2,
                                 const Eigen::Vector3d& force_end_mps2, SampleTiming timing) {
  if (timing == SampleTiming::instantaneous) {
    return 0.5 * (attitude_start * force_start_mps2 + attitude_end * force_end_mps2);
  }
  return attitude_start.slerp(0.5, attitude_end) * force_end_mps2;
}

}  // namespace divenav
