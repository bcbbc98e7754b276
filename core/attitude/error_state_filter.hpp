#pragma once
// The 3-D error-state (multiplicative) extended Kalman filter on the orientation quaternion
// with gyro-bias states (Markley 2003; Solà 2017, "Quaternion kinematics for the error-state
// Kalman filter", §6-7). Nominal state: q (device -> ENU) and the gyro bias b. Error state
// δx = [δθ, δb] (6): the true orientation is q ⊗ exp(δθ) with δθ in device axes, the true bias
// b + δb. This file holds the "how to fuse" mathematics only; "when to fuse" (gates, rates)
// lives in ekf_attitude.cpp. The process model is a free function because the RTS smoother's
// backward pass must repeat exactly the step the forward pass made.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "math/rotation.hpp"

namespace divenav {

class SmootherTape;
enum class UpdateKind : std::uint8_t;

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// A covariance kept for the smoother's backward pass: the 21 coefficients of the upper triangle
// in single precision (84 bytes instead of 288: a two-hour log at 100 Hz keeps 60 MB, not 200).
struct PackedCovariance {
  std::array<float, 21> upper{};
  [[nodiscard]] static PackedCovariance pack(const Matrix6d& m);
  [[nodiscard]] Matrix6d unpack() const;
};

// Inverse of a symmetric positive-definite 6×6 matrix by 3×3 blocks (Schur complement): the
// closed-form 3×3 inverses make it several times faster than a general 6×6 factorisation.
[[nodiscard]] Matrix6d spd_inverse(const Matrix6d& m);

struct AttitudeState {
  Eigen::Quaterniond device_to_enu = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
};

struct ProcessNoise {
  double gyro_noise_radps_rthz = 1.7e-4;   // angle random walk
  double gyro_bias_walk_radps_rts = 3e-5;  // bias random walk
  // Gyro scale-factor and axis-misalignment error, as a fraction of the rate: enters as extra
  // angle noise of variance (s·|ω|)²·dt·τ_s per step (an error held for about τ_s = 1 s).
  double gyro_scale_error = 0.0;
  // A gap in the samples (a phone dropping data): a step longer than `gap_threshold_s` holds a
  // rate the device did not keep. The turn it missed is unknown: each δθ axis gets
  // (gap_rate_sigma · dt)² more, so that the gravity and compass gates let the first samples
  // after the gap pull the attitude back instead of rejecting them as outliers.
  double gap_threshold_s = std::numeric_limits<double>::infinity();
  double gap_rate_sigma_radps = 0.2;  // a diver's turn (12°/s) and kick oscillation, 1σ

  // Variance added per step to each δθ axis for the (bias-corrected) rate, and to each δb axis.
  [[nodiscard]] double angle_variance(const Eigen::Vector3d& rate_radps, double dt_s) const;
  [[nodiscard]] double bias_variance(double dt_s) const;
};

// One prediction from row k to row k+1 with the gyro sample of row k+1 held over dt.
struct PredictedStep {
  AttitudeState state;
  Eigen::Quaterniond rotation;         // exp((ω − b)·δt), the step's turn in device axes
  Eigen::Matrix3d rotation_transpose;  // exp(−[ω δt]×): the δθ block of the transition
  double dt_s = 0.0;                   // the δb -> δθ block of the transition is −dt·I
  Matrix6d cross;                      // P(k|k)·Φᵀ (the smoother's gain needs it too)
  Matrix6d covariance;                 // P(k+1|k) = Φ·P(k|k)·Φᵀ + Q
};

[[nodiscard]] PredictedStep predict_step(const AttitudeState& state, const Matrix6d& covariance,
                                         const Eigen::Vector3d& gyro_radps, double dt_s,
                                         const ProcessNoise& noise);

// out = M·Φᵀ (`out` must not be `m`).
void times_transition_transpose(const PredictedStep& step, const Matrix6d& m, Matrix6d& out);

// x ⊕ δx and x_a ⊖ x_b (the error that turns x_b into x_a).
[[nodiscard]] AttitudeState inject(const AttitudeState& state, const Vector6d& error);
[[nodiscard]] Vector6d difference(const AttitudeState& a, const AttitudeState& b);

// The variance of the heading (rad²): the yaw part of δθ seen about ENU up.
[[nodiscard]] double heading_variance_rad2(const AttitudeState& state, const Matrix6d& covariance);

class ErrorStateFilter {
 public:
  ErrorStateFilter(const AttitudeState& initial, const Matrix6d& covariance,
                   const ProcessNoise& noise);

  void predict(const Eigen::Vector3d& gyro_radps, double dt_s);
  // The rotation of the last prediction (device frame), exp((ω − b)·δt).
  [[nodiscard]] const Eigen::Quaterniond& last_step_rotation() const { return last_step_; }

  // The accelerometer as a measurement of "up": direction of the specific force, noise
  // `sigma_rad` (standard deviation of the direction, per axis). Returns the normalised
  // innovation (chi-square value) that was tested against `gate_chi2`; the update is skipped
  // when it exceeds the gate.
  double update_gravity(const Eigen::Vector3d& accel_body, double sigma_rad, double gate_chi2);

  // The magnetometer as a heading measurement: the yaw angle between the field rotated into ENU
  // and the reference field `reference_enu` (only their horizontal parts are compared). The
  // Jacobian includes the measured yaw's dependence on tilt about the field's horizontal
  // direction (through the dip), so tilt and heading stay consistent. Returns the chi-square
  // value, skipping the update above `gate_chi2`.
  double update_heading(const Eigen::Vector3d& mag_body, const Eigen::Vector3d& reference_enu,
                        double sigma_rad, double gate_chi2);

  // Zero angular rate while the device is still: the gyro reads only its bias. Returns the
  // chi-square value; above `gate_chi2` (a slow steady turn is not rest) nothing is fused.
  double update_zero_rate(const Eigen::Vector3d& gyro_radps, double sigma_radps, double gate_chi2);

  // From now on every accepted update is recorded on `tape` (null: stop), tagged with `row`.
  void record_updates(SmootherTape* tape) { tape_ = tape; }
  void set_row(std::uint32_t row) { row_ = row; }

  [[nodiscard]] const AttitudeState& state() const { return state_; }
  [[nodiscard]] const Matrix6d& covariance() const { return covariance_; }
  [[nodiscard]] double heading_sigma_deg() const;

 private:
  template <int Rows>
  double fuse(const Eigen::Matrix<double, Rows, 6>& h,
              const Eigen::Matrix<double, Rows, 1>& innovation,
              const Eigen::Matrix<double, Rows, Rows>& noise, double gate_chi2, UpdateKind kind,
              const Eigen::Vector3d& h_parameters);

  AttitudeState state_;
  Matrix6d covariance_;
  ProcessNoise noise_;
  SmootherTape* tape_ = nullptr;
  Eigen::Quaterniond last_step_ = Eigen::Quaterniond::Identity();
  std::uint32_t row_ = 0;
};

}  // namespace divenav
