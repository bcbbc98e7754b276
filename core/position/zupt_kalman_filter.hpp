#pragma once
// Error-state Kalman filter for strapdown navigation with zero-velocity updates (Foxlin,
// "Pedestrian tracking with shoe-mounted inertial sensors", IEEE CG&A 2005; Nilsson et al.,
// OpenShoe, 2012). Nominal state: position, velocity (ENU), attitude (device→ENU), accelerometer
// and gyro biases. Error state (15): δp, δv, δθ (world-frame small rotation, q = Exp(δθ) ⊗ q̂),
// δb_a, δb_g. Zero velocity and zero angular rate are measurements, so the covariance grows
// with the noise between updates and heading (unobservable) keeps growing.
// A foot's violent swing adds errors far above the sensor's white noise (vibration, scale and
// cross-axis effects at 5 g): `set_motion_noise` adds them as world-frame white acceleration
// noise while the foot swings, so the velocity error grows as a random walk that the next ZUPT
// sees, the position is corrected by about half of it times the swing's duration (the mean of
// linear-interpolation drift removal), and keeps the Brownian-bridge uncertainty q² T³/12.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "math/sample_timing.hpp"

namespace divenav {

struct ZuptFilterNoise {
  double accel_noise_density_mps2_per_sqrt_hz = 2e-3;  // white specific-force noise
  double gyro_noise_density_radps_per_sqrt_hz = 2e-4;  // white rate noise (angle random walk)
  double accel_bias_walk_mps2_per_sqrt_s = 1e-4;       // slow accelerometer bias wander
  double gyro_bias_walk_radps_per_sqrt_s = 1e-5;       // slow gyro bias wander
};

struct ZuptFilterInitial {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond device_to_enu = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  double velocity_sigma_mps = 0.01;
  double tilt_sigma_rad = 0.01;
  double heading_sigma_rad = 0.0;  // 0: the start heading defines the frame
  double accel_bias_sigma_mps2 = 0.05;
  double gyro_bias_sigma_radps = 0.002;
};

class ZuptKalmanFilter {
 public:
  static constexpr int kStates = 15;
  using Covariance = Eigen::Matrix<double, kStates, kStates>;

  ZuptKalmanFilter(const ZuptFilterInitial& initial, const ZuptFilterNoise& noise,
                   double gravity_mps2, SampleTiming timing = SampleTiming::interval_mean);

  // Strapdown propagation over `dt_s` to the samples given, which are the interval's end; the
  // previous call's samples are its start (the first call, or dt ≤ 0, only records them).
  void predict(double dt_s, const Eigen::Vector3d& specific_force_mps2,
               const Eigen::Vector3d& gyro_radps);
  // Extra white acceleration noise in the world frame (density per axis, m s⁻² Hz⁻½) until set
  // back to zero: the swing's errors (see above).
  void set_motion_noise(const Eigen::Vector3d& density_enu_mps2_per_sqrt_hz) {
    motion_noise_enu_ = density_enu_mps2_per_sqrt_hz;
  }
  // The device is not moving: v = 0 with 1σ `sigma_mps` per axis.
  void update_zero_velocity(double sigma_mps);
  // The device is not turning: the gyro reads its bias, with 1σ `sigma_radps` per axis.
  void update_zero_rate(const Eigen::Vector3d& gyro_radps, double sigma_radps);
  // The sensor's height is `height_m` with 1σ `sigma_m` (a level floor: the foot is back at
  // the height of its previous stance, foot_zupt.hpp).
  void update_height(double height_m, double sigma_m);
  // Residual 0 − v̂, as the next ZUPT will see it.
  [[nodiscard]] Eigen::Vector3d zero_velocity_residual_mps() const { return -velocity_mps_; }

  [[nodiscard]] const Eigen::Vector3d& position_m() const { return position_m_; }
  [[nodiscard]] const Eigen::Vector3d& velocity_mps() const { return velocity_mps_; }
  [[nodiscard]] const Eigen::Quaterniond& device_to_enu() const { return attitude_; }
  [[nodiscard]] const Eigen::Vector3d& accel_bias_mps2() const { return accel_bias_mps2_; }
  [[nodiscard]] const Eigen::Vector3d& gyro_bias_radps() const { return gyro_bias_radps_; }
  // The sensor readings corrected for the estimated biases.
  [[nodiscard]] Eigen::Vector3d corrected_specific_force_mps2(
      const Eigen::Vector3d& measured) const;
  [[nodiscard]] Eigen::Vector3d corrected_rate_radps(const Eigen::Vector3d& measured) const;
  [[nodiscard]] const Covariance& covariance() const { return covariance_; }
  [[nodiscard]] Eigen::Matrix2d horizontal_covariance_m2() const {
    return covariance_.topLeftCorner<2, 2>();
  }

 private:
  // Kalman update of the error state, Joseph form, then injection into the nominal state.
  template <int Rows>
  void correct(const Eigen::Matrix<double, Rows, kStates>& h,
               const Eigen::Matrix<double, Rows, 1>& residual, double sigma);
  void inject(const Eigen::Matrix<double, kStates, 1>& error);

  ZuptFilterNoise noise_;
  SampleTiming timing_;
  Eigen::Vector3d gravity_enu_mps2_;
  Eigen::Vector3d position_m_;
  Eigen::Vector3d velocity_mps_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude_;
  Eigen::Vector3d accel_bias_mps2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_radps_;
  Eigen::Vector3d motion_noise_enu_ = Eigen::Vector3d::Zero();
  Covariance covariance_ = Covariance::Zero();
  bool has_previous_sample_ = false;
  Eigen::Vector3d previous_force_mps2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d previous_rate_radps_ = Eigen::Vector3d::Zero();
};

}  // namespace divenav
