#include "support/synthetic_imu.hpp"

#include <cmath>

#include "math/rotation.hpp"

namespace divenav::test {

SyntheticImu::SyntheticImu(double rate_hz, SyntheticErrors errors, unsigned seed, bool with_mag)
    : rate_hz_(rate_hz), errors_(errors), rng_(seed), with_mag_(with_mag) {
  log_.source = "synthetic";
  log_.device = "synthetic imu";
}

Eigen::Vector3d SyntheticImu::noise(double sigma) {
  if (sigma == 0.0) return Eigen::Vector3d::Zero();
  return Eigen::Vector3d(unit_(rng_), unit_(rng_), unit_(rng_)) * sigma;
}

void SyntheticImu::step(const Eigen::Vector3d& accel_enu_mps2, const Eigen::Vector3d& rate_radps) {
  const Eigen::Quaterniond enu_to_device = attitude_.conjugate();
  const Eigen::Vector3d specific_force =
      enu_to_device * (accel_enu_mps2 + Eigen::Vector3d(0.0, 0.0, kGravity));
  log_.t_s.push_back(t_s_);
  log_.accel_mps2.push_back(errors_.accel_scale.cwiseProduct(specific_force) +
                            errors_.accel_bias_mps2 + noise(errors_.accel_noise_mps2));
  log_.gyro_radps.push_back(rate_radps + errors_.gyro_bias_radps + noise(errors_.gyro_noise_radps));
  if (with_mag_) {
    const Eigen::Vector3d field_device = enu_to_device * field_enu_uT(field_);
    log_.mag_uT.push_back(errors_.soft_iron * field_device + errors_.hard_iron_uT +
                          noise(errors_.mag_noise_uT));
  }
  const double dt = 1.0 / rate_hz_;
  attitude_ = (attitude_ * exp_rotation(rate_radps * dt)).normalized();
  t_s_ += dt;
}

void SyntheticImu::hold(double duration_s) {
  const auto samples = static_cast<long>(std::lround(duration_s * rate_hz_));
  for (long i = 0; i < samples; ++i) step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

void SyntheticImu::rotate(const Eigen::Vector3d& rate_radps, double duration_s) {
  const auto samples = static_cast<long>(std::lround(duration_s * rate_hz_));
  for (long i = 0; i < samples; ++i) step(Eigen::Vector3d::Zero(), rate_radps);
}

}  // namespace divenav::test
