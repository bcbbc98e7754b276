#include "position/zupt_kalman_filter.hpp"

#include "math/rotation.hpp"
#include "math/sample_timing.hpp"

namespace divenav {
namespace {

// Error-state blocks.
constexpr int kPos = 0, kVel = 3, kAtt = 6, kAccBias = 9, kGyroBias = 12;

}  // namespace

ZuptKalmanFilter::ZuptKalmanFilter(const ZuptFilterInitial& initial, const ZuptFilterNoise& noise,
                                   double gravity_mps2, SampleTiming timing)
    : noise_(noise),
      timing_(timing),
      gravity_enu_mps2_(0.0, 0.0, gravity_mps2),
      position_m_(initial.position_m),
      attitude_(initial.device_to_enu.normalized()),
      gyro_bias_radps_(initial.gyro_bias_radps) {
  auto variance = [](double sigma) { return sigma * sigma; };
  covariance_.block<3, 3>(kVel, kVel).diagonal().setConstant(variance(initial.velocity_sigma_mps));
  covariance_(kAtt, kAtt) = variance(initial.tilt_sigma_rad);
  covariance_(kAtt + 1, kAtt + 1) = variance(initial.tilt_sigma_rad);
  covariance_(kAtt + 2, kAtt + 2) = variance(initial.heading_sigma_rad);
  covariance_.block<3, 3>(kAccBias, kAccBias)
      .diagonal()
      .setConstant(variance(initial.accel_bias_sigma_mps2));
  covariance_.block<3, 3>(kGyroBias, kGyroBias)
      .diagonal()
      .setConstant(variance(initial.gyro_bias_sigma_radps));
}

Eigen::Vector3d ZuptKalmanFilter::corrected_specific_force_mps2(
    const Eigen::Vector3d& measured) const {
  return measured - accel_bias_mps2_;
}

Eigen::Vector3d ZuptKalmanFilter::corrected_rate_radps(const Eigen::Vector3d& measured) const {
  return measured - gyro_bias_radps_;
}

void ZuptKalmanFilter::predict(double dt_s, const Eigen::Vector3d& specific_force_mps2,
                               const Eigen::Vector3d& gyro_radps) {
  if (!has_previous_sample_ || !(dt_s > 0.0)) {
    previous_force_mps2_ = specific_force_mps2;
    previous_rate_radps_ = gyro_radps;
    has_previous_sample_ = true;
    return;
  }
  // Second order, with readings used as what they stand for (math/sample_timing.hpp).
  const Eigen::Vector3d rate = corrected_rate_radps(gyro_radps);
  const Eigen::Vector3d force = corrected_specific_force_mps2(specific_force_mps2);
  const Eigen::Quaterniond start = attitude_;
  attitude_ = (attitude_ *
               rotation_increment(corrected_rate_radps(previous_rate_radps_), rate, dt_s, timing_))
                  .normalized();
  const Eigen::Matrix3d r_end = attitude_.toRotationMatrix();
  const Eigen::Vector3d force_enu = mean_world_force(
      start, attitude_, corrected_specific_force_mps2(previous_force_mps2_), force, timing_);
  const Eigen::Vector3d acceleration = force_enu - gravity_enu_mps2_;  // seed eq. 2
  position_m_ += dt_s * velocity_mps_ + 0.5 * dt_s * dt_s * acceleration;
  velocity_mps_ += dt_s * acceleration;
  previous_force_mps2_ = specific_force_mps2;
  previous_rate_radps_ = gyro_radps;

  // Error dynamics: δṗ = δv, δv̇ = −[C f]× δθ − C δb_a, δθ̇ = −C δb_g (first-order
  // discretised; C anywhere in the interval is good to first order).
  Covariance f = Covariance::Identity();
  f.block<3, 3>(kPos, kVel).diagonal().setConstant(dt_s);
  f.block<3, 3>(kVel, kAtt) = -skew(force_enu) * dt_s;
  f.block<3, 3>(kVel, kAccBias) = -r_end * dt_s;
  f.block<3, 3>(kAtt, kGyroBias) = -r_end * dt_s;
  Covariance q = Covariance::Zero();
  auto density = [&](int block, double d) {
    q.block<3, 3>(block, block).diagonal().setConstant(d * d * dt_s);
  };
  density(kVel, noise_.accel_noise_density_mps2_per_sqrt_hz);
  density(kAtt, noise_.gyro_noise_density_radps_per_sqrt_hz);
  density(kAccBias, noise_.accel_bias_walk_mps2_per_sqrt_s);
  density(kGyroBias, noise_.gyro_bias_walk_radps_per_sqrt_s);
  q.block<3, 3>(kVel, kVel).diagonal() += motion_noise_enu_.cwiseAbs2() * dt_s;
  covariance_ = f * covariance_ * f.transpose() + q;
}

void ZuptKalmanFilter::update_zero_velocity(double sigma_mps) {
  Eigen::Matrix<double, 3, kStates> h = Eigen::Matrix<double, 3, kStates>::Zero();
  h.block<3, 3>(0, kVel).setIdentity();
  correct<3>(h, -velocity_mps_, sigma_mps);
}

void ZuptKalmanFilter::update_zero_rate(const Eigen::Vector3d& gyro_radps, double sigma_radps) {
  Eigen::Matrix<double, 3, kStates> h = Eigen::Matrix<double, 3, kStates>::Zero();
  h.block<3, 3>(0, kGyroBias).setIdentity();
  correct<3>(h, gyro_radps - gyro_bias_radps_, sigma_radps);
}

void ZuptKalmanFilter::update_height(double height_m, double sigma_m) {
  Eigen::Matrix<double, 1, kStates> h = Eigen::Matrix<double, 1, kStates>::Zero();
  h(0, kPos + 2) = 1.0;
  correct<1>(h, Eigen::Matrix<double, 1, 1>(height_m - position_m_.z()), sigma_m);
}

template <int Rows>
void ZuptKalmanFilter::correct(const Eigen::Matrix<double, Rows, kStates>& h,
                               const Eigen::Matrix<double, Rows, 1>& residual, double sigma) {
  using Square = Eigen::Matrix<double, Rows, Rows>;
  const Square r = Square::Identity() * (sigma * sigma);
  const Square s = h * covariance_ * h.transpose() + r;
  const Eigen::Matrix<double, kStates, Rows> k = covariance_ * h.transpose() * s.inverse();
  const Covariance i_kh = Covariance::Identity() - k * h;
  // Joseph form keeps the covariance symmetric positive definite over ~10⁵ updates.
  covariance_ = i_kh * covariance_ * i_kh.transpose() + k * r * k.transpose();
  inject(k * residual);
}

void ZuptKalmanFilter::inject(const Eigen::Matrix<double, kStates, 1>& error) {
  position_m_ += error.segment<3>(kPos);
  velocity_mps_ += error.segment<3>(kVel);
  attitude_ = (exp_rotation(error.segment<3>(kAtt)) * attitude_).normalized();
  accel_bias_mps2_ += error.segment<3>(kAccBias);
  gyro_bias_radps_ += error.segment<3>(kGyroBias);
}

}  // namespace divenav
