#include "attitude/error_state_filter.hpp"

#include <Eigen/LU>
#include <cmath>

#include "attitude/smoother_tape.hpp"
#include "math/rotation.hpp"

namespace divenav {
namespace {

constexpr double kScaleErrorHold_s = 1.0;

}  // namespace

PackedCovariance PackedCovariance::pack(const Matrix6d& m) {
  PackedCovariance out;
  std::size_t k = 0;
  for (int r = 0; r < 6; ++r) {
    for (int c = r; c < 6; ++c) out.upper[k++] = static_cast<float>(m(r, c));
  }
  return out;
}

Matrix6d PackedCovariance::unpack() const {
  Matrix6d m;
  std::size_t k = 0;
  for (int r = 0; r < 6; ++r) {
    for (int c = r; c < 6; ++c) m(r, c) = m(c, r) = static_cast<double>(upper[k++]);
  }
  return m;
}

Matrix6d spd_inverse(const Matrix6d& m) {
  const Eigen::Matrix3d a_inv = m.topLeftCorner<3, 3>().inverse();
  const Eigen::Matrix3d b = m.topRightCorner<3, 3>();
  const Eigen::Matrix3d a_inv_b = a_inv * b;
  const Eigen::Matrix3d schur_inv =
      (m.bottomRightCorner<3, 3>() - b.transpose() * a_inv_b).inverse();
  const Eigen::Matrix3d upper_right = -a_inv_b * schur_inv;
  Matrix6d out;
  out.topLeftCorner<3, 3>() = a_inv - upper_right * a_inv_b.transpose();
  out.topRightCorner<3, 3>() = upper_right;
  out.bottomLeftCorner<3, 3>() = upper_right.transpose();
  out.bottomRightCorner<3, 3>() = schur_inv;
  return out;
}

double ProcessNoise::angle_variance(const Eigen::Vector3d& rate_radps, double dt_s) const {
  const double scale = gyro_scale_error * rate_radps.norm();
  const double white =
      (gyro_noise_radps_rthz * gyro_noise_radps_rthz + scale * scale * kScaleErrorHold_s) * dt_s;
  if (!(dt_s > gap_threshold_s)) return white;
  const double missed_rad = gap_rate_sigma_radps * dt_s;
  return white + missed_rad * missed_rad;
}

double ProcessNoise::bias_variance(double dt_s) const {
  return gyro_bias_walk_radps_rts * gyro_bias_walk_radps_rts * dt_s;
}

PredictedStep predict_step(const AttitudeState& state, const Matrix6d& covariance,
                           const Eigen::Vector3d& gyro_radps, double dt_s,
                           const ProcessNoise& noise) {
  PredictedStep step;
  const Eigen::Vector3d rate = gyro_radps - state.gyro_bias_radps;
  const Eigen::Quaterniond delta = exp_rotation(rate * dt_s);
  step.rotation = delta;
  step.state.device_to_enu = (state.device_to_enu * delta).normalized();
  step.state.gyro_bias_radps = state.gyro_bias_radps;
  step.rotation_transpose = delta.conjugate().toRotationMatrix();
  step.dt_s = dt_s;
  // Written in place: a returned 6×6 copied into the member was a tenth of the step's time.
  times_transition_transpose(step, covariance, step.cross);
  // Φ·X with Φ = [[Rᵀ, −dt I], [0, I]]: top rows Rᵀ·X_top − dt·X_bottom, bottom rows unchanged.
  step.covariance.topRows<3>().noalias() = step.rotation_transpose * step.cross.topRows<3>();
  step.covariance.topRows<3>() -= dt_s * step.cross.bottomRows<3>();
  step.covariance.bottomRows<3>() = step.cross.bottomRows<3>();
  step.covariance.diagonal().head<3>().array() += noise.angle_variance(rate, dt_s);
  step.covariance.diagonal().tail<3>().array() += noise.bias_variance(dt_s);
  return step;
}

void times_transition_transpose(const PredictedStep& step, const Matrix6d& m, Matrix6d& out) {
  // Φᵀ = [[R, 0], [−dt I, I]]: columns of M·Φᵀ are [M_θ·R − dt·M_b, M_b] blockwise.
  out.leftCols<3>().noalias() = m.leftCols<3>() * step.rotation_transpose.transpose();
  out.leftCols<3>() -= step.dt_s * m.rightCols<3>();
  out.rightCols<3>() = m.rightCols<3>();
}

AttitudeState inject(const AttitudeState& state, const Vector6d& error) {
  AttitudeState out;
  out.device_to_enu = (state.device_to_enu * exp_rotation(error.head<3>())).normalized();
  out.gyro_bias_radps = state.gyro_bias_radps + error.tail<3>();
  return out;
}

Vector6d difference(const AttitudeState& a, const AttitudeState& b) {
  Vector6d out;
  out.head<3>() = log_rotation(b.device_to_enu.conjugate() * a.device_to_enu);
  out.tail<3>() = a.gyro_bias_radps - b.gyro_bias_radps;
  return out;
}

double heading_variance_rad2(const AttitudeState& state, const Matrix6d& covariance) {
  // Yaw error about ENU up = (R δθ)_z = u·δθ with u = Rᵀ e_z, "up" in device axes.
  const Eigen::Vector3d up_body = state.device_to_enu.conjugate() * Eigen::Vector3d::UnitZ();
  return up_body.dot(covariance.topLeftCorner<3, 3>() * up_body);
}

ErrorStateFilter::ErrorStateFilter(const AttitudeState& initial, const Matrix6d& covariance,
                                   const ProcessNoise& noise)
    : state_(initial), covariance_(covariance), noise_(noise) {}

void ErrorStateFilter::predict(const Eigen::Vector3d& gyro_radps, double dt_s) {
  const PredictedStep step = predict_step(state_, covariance_, gyro_radps, dt_s, noise_);
  state_ = step.state;
  covariance_ = step.covariance;
  last_step_ = step.rotation;
}

template <int Rows>
double ErrorStateFilter::fuse(const Eigen::Matrix<double, Rows, 6>& h,
                              const Eigen::Matrix<double, Rows, 1>& innovation,
                              const Eigen::Matrix<double, Rows, Rows>& noise, double gate_chi2,
                              UpdateKind kind, const Eigen::Vector3d& h_parameters) {
  const Eigen::Matrix<double, 6, Rows> ph = covariance_ * h.transpose();
  // S is at most 3×3: Eigen's closed-form inverse is exact enough and far cheaper than a solver.
  const Eigen::Matrix<double, Rows, Rows> s = h * ph + noise;
  const Eigen::Matrix<double, Rows, Rows> s_inverse = s.inverse();
  const double chi2 = innovation.dot(s_inverse * innovation);
  if (!(chi2 <= gate_chi2)) return chi2;
  const Eigen::Matrix<double, 6, Rows> gain = ph * s_inverse;
  if (tape_ != nullptr) tape_->record<Rows>(row_, kind, h_parameters, innovation, gain, s);
  state_ = inject(state_, gain * innovation);
  covariance_.noalias() -= gain * ph.transpose();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval();
  return chi2;
}

double ErrorStateFilter::update_gravity(const Eigen::Vector3d& accel_body, double sigma_rad,
                                        double gate_chi2) {
  const Eigen::Vector3d up_body = state_.device_to_enu.conjugate() * Eigen::Vector3d::UnitZ();
  // h(q ⊗ exp(δθ)) = exp(−[δθ]×)·u ≈ u + [u]×·δθ.
  Eigen::Matrix<double, 3, 6> h = Eigen::Matrix<double, 3, 6>::Zero();
  h.leftCols<3>() = skew(up_body);
  const Eigen::Vector3d innovation = accel_body.normalized() - up_body;
  const Eigen::Matrix3d noise = Eigen::Matrix3d::Identity() * (sigma_rad * sigma_rad);
  return fuse<3>(h, innovation, noise, gate_chi2, UpdateKind::gravity, up_body);
}

double ErrorStateFilter::update_heading(const Eigen::Vector3d& mag_body,
                                        const Eigen::Vector3d& reference_enu, double sigma_rad,
                                        double gate_chi2) {
  const Eigen::Vector3d field_enu = state_.device_to_enu * mag_body;
  const double measured_east = field_enu.x(), measured_north = field_enu.y();
  // Signed angle (CCW about up) from the measured horizontal field to the reference's: the yaw
  // error ε of the estimate, since R_true = Rz(ε)·R makes the estimate see the field at Rz(−ε)·B.
  const double angle =
      std::atan2(measured_east * reference_enu.y() - measured_north * reference_enu.x(),
                 measured_east * reference_enu.x() + measured_north * reference_enu.y());
  Eigen::Matrix<double, 1, 6> h = Eigen::Matrix<double, 1, 6>::Zero();
  // The measured yaw depends on the tilt too where the field dips: with v = R·m and h² its
  // horizontal length, ∂(yaw)/∂ε = (−v_z·v_x/h², −v_z·v_y/h², 1) for an earth-frame error ε, i.e.
  // (0, tan(dip), 1) for a field pointing north. ε = R·δθ turns it into device axes.
  const double h2 = measured_east * measured_east + measured_north * measured_north;
  const Eigen::Vector3d h_world(-field_enu.z() * measured_east / h2,
                                -field_enu.z() * measured_north / h2, 1.0);
  h.leftCols<3>() = (state_.device_to_enu.conjugate() * h_world).transpose();
  const Eigen::Matrix<double, 1, 1> innovation(angle);
  const Eigen::Matrix<double, 1, 1> noise(sigma_rad * sigma_rad);
  return fuse<1>(h, innovation, noise, gate_chi2, UpdateKind::heading, h.leftCols<3>().transpose());
}

double ErrorStateFilter::update_zero_rate(const Eigen::Vector3d& gyro_radps, double sigma_radps,
                                          double gate_chi2) {
  Eigen::Matrix<double, 3, 6> h = Eigen::Matrix<double, 3, 6>::Zero();
  h.rightCols<3>().setIdentity();
  const Eigen::Vector3d innovation = gyro_radps - state_.gyro_bias_radps;
  const Eigen::Matrix3d noise = Eigen::Matrix3d::Identity() * (sigma_radps * sigma_radps);
  return fuse<3>(h, innovation, noise, gate_chi2, UpdateKind::zero_rate, Eigen::Vector3d::Zero());
}

double ErrorStateFilter::heading_sigma_deg() const {
  return rad_to_deg(std::sqrt(std::max(0.0, heading_variance_rad2(state_, covariance_))));
}

}  // namespace divenav
