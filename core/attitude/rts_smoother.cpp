#include "attitude/rts_smoother.hpp"

#include <cmath>

#include "attitude/complementary_filter.hpp"
#include "attitude/magnetometer_lag.hpp"
#include "math/rotation.hpp"

namespace divenav {

std::vector<unsigned char> dilate_flags(const std::vector<double>& t_s,
                                        const std::vector<unsigned char>& flags, double margin_s) {
  std::vector<unsigned char> out(flags.size(), 0);
  // Forward sweep spreads each flag to the rows after it, backward sweep to the rows before.
  double last_s = -INFINITY;
  for (std::size_t i = 0; i < flags.size(); ++i) {
    if (flags[i]) last_s = t_s[i];
    out[i] = t_s[i] - last_s <= margin_s;
  }
  last_s = INFINITY;
  for (std::size_t i = flags.size(); i-- > 0;) {
    if (flags[i]) last_s = t_s[i];
    out[i] = out[i] || last_s - t_s[i] <= margin_s;
  }
  return out;
}

std::vector<unsigned char> disturbance_flags(const SensorLog& log, const AttitudeSetup& setup,
                                             const EkfSettings& filter) {
  std::vector<unsigned char> flags(log.size(), 0);
  if (!setup.absolute_heading) return flags;
  ComplementarySettings tilt_only;
  tilt_only.gate = filter.gate;
  ComplementaryFilter tilt(setup.initial_attitude, tilt_only);
  const FieldTest test(setup.reference, filter.gate);
  LagCompensator lag(setup.mag_lag.lag_s);
  double last_accel_s = log.t_s.front();
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (i > 0)
      tilt.integrate(setup.gyro_radps[i] - setup.gyro_bias_radps,
                     std::max(0.0, log.t_s[i] - log.t_s[i - 1]));
    lag.step_by(log.t_s[i], i > 0 ? tilt.last_step_rotation() : Eigen::Quaterniond::Identity());
    const Eigen::Vector3d& accel = log.accel_mps2[i];
    if (!accel.hasNaN() && accel_near_gravity(accel, setup.reference, filter.gate)) {
      tilt.correct_tilt(accel, log.t_s[i] - last_accel_s);
      last_accel_s = log.t_s[i];
    }
    if (setup.mag_uT[i].hasNaN()) continue;
    const Eigen::Vector3d up_body = tilt.device_to_enu().conjugate() * Eigen::Vector3d::UnitZ();
    flags[i] = !test.undisturbed(lag.compensate(setup.mag_uT[i]), up_body);
  }
  return flags;
}

namespace {

// The smoother's adjoint variables at one row (Bierman 1977, "Factorization Methods for
// Discrete Sequential Estimation", §X; the modified Bryson–Frazier smoother): λ and Λ with
// x^s = x − P·λ and P^s = P − P·Λ·P for the filter's estimate (x, P) at the same point.
struct Adjoint {
  Vector6d lambda = Vector6d::Zero();
  Matrix6d big = Matrix6d::Zero();
};

// Backward through one update: λ̃ = −Hᵀ·S⁻¹·ν + Cᵀ·λ, Λ̃ = Hᵀ·S⁻¹·H + Cᵀ·Λ·C with C = I − K·H;
// and the filter's covariance before it, P⁻ = P⁺ + K·S·Kᵀ.
template <int R>
void back_through_update(const RecordedUpdate& update, Adjoint& adjoint, Matrix6d& p,
                         Eigen::Vector3d& bias) {
  const Eigen::Matrix<double, R, 6> h = update.h.topRows<R>();
  const Eigen::Matrix<double, R, R> s = update.s.topLeftCorner<R, R>();
  const Eigen::Matrix<double, R, R> s_inverse = s.inverse();
  const Eigen::Matrix<double, 6, R> k = update.gain.leftCols<R>();
  const Eigen::Matrix<double, R, 1> innovation = update.innovation.head<R>();
  const Eigen::Matrix<double, R, 1> k_lambda = k.transpose() * adjoint.lambda;
  adjoint.lambda -= h.transpose() * (k_lambda + s_inverse * innovation);
  // Cᵀ·Λ·C = Λ − Hᵀ·Mᵀ − M·H + Hᵀ·(Kᵀ·M)·H with M = Λ·K.
  const Eigen::Matrix<double, 6, R> m = adjoint.big * k;
  const Eigen::Matrix<double, R, R> core = k.transpose() * m + s_inverse;
  const Eigen::Matrix<double, 6, R> left = h.transpose() * core - m;
  adjoint.big.noalias() += left * h;
  adjoint.big.noalias() -= h.transpose() * m.transpose();
  p.noalias() += k * s * k.transpose();
  bias -= (k * innovation).template tail<3>();
}

// Backward through the prediction k−1 -> k: λ = Φᵀ·λ, Λ = Φᵀ·Λ·Φ with Φ = [[A, −δt·I], [0, I]]
// (A = exp(−[ω δt]×)), written in 3×3 blocks.
void back_through_prediction(const Eigen::Matrix3d& a, double dt_s, Adjoint& adjoint) {
  const Eigen::Vector3d top = adjoint.lambda.head<3>();
  adjoint.lambda.head<3>() = a.transpose() * top;
  adjoint.lambda.tail<3>() -= dt_s * top;
  const Eigen::Matrix3d m11 = adjoint.big.topLeftCorner<3, 3>();
  const Eigen::Matrix3d m12 = adjoint.big.topRightCorner<3, 3>();
  const Eigen::Matrix3d t12 = a.transpose() * (m12 - dt_s * m11);
  adjoint.big.topLeftCorner<3, 3>() = a.transpose() * m11 * a;
  adjoint.big.topRightCorner<3, 3>() = t12;
  adjoint.big.bottomLeftCorner<3, 3>() = t12.transpose();
  adjoint.big.bottomRightCorner<3, 3>() += dt_s * dt_s * m11 - dt_s * (m12 + m12.transpose());
}

// The filter's covariance one row earlier where no update happened in between:
// P(k−1|k−1) = Φ⁻¹·(P(k|k−1) − Q)·Φ⁻ᵀ with Φ⁻¹ = [[Aᵀ, δt·Aᵀ], [0, I]].
void covariance_before_prediction(const Eigen::Matrix3d& a, double dt_s, double angle_variance,
                                  double bias_variance, Matrix6d& p) {
  p.diagonal().head<3>().array() -= angle_variance;
  p.diagonal().tail<3>().array() -= bias_variance;
  const Eigen::Matrix3d m12 = p.topRightCorner<3, 3>();
  const Eigen::Matrix3d m22 = p.bottomRightCorner<3, 3>();
  const Eigen::Matrix3d inner =
      p.topLeftCorner<3, 3>() + dt_s * (m12 + m12.transpose()) + dt_s * dt_s * m22;
  const Eigen::Matrix3d t12 = a.transpose() * (m12 + dt_s * m22);
  p.topLeftCorner<3, 3>() = a.transpose() * inner * a;
  p.topRightCorner<3, 3>() = t12;
  p.bottomLeftCorner<3, 3>() = t12.transpose();
}

// The forward pass the smoother works on: the EKF with the widened disturbance veto.
EkfRun smoother_forward_pass(const SensorLog& log, const AttitudeSetup& setup,
                             const EkfSettings& filter, const SmootherSettings& settings,
                             EkfRecording recording) {
  std::vector<unsigned char> allowed =
      dilate_flags(log.t_s, disturbance_flags(log, setup, filter), settings.disturbance_margin_s);
  for (auto& flag : allowed) flag = !flag;
  return run_ekf(log, setup, filter, recording, &allowed);
}

void back_through_updates(const RowUpdates& row, Adjoint& adjoint, Matrix6d& p,
                          Eigen::Vector3d& bias) {
  for (int i = row.count; i-- > 0;) {
    const RecordedUpdate& update = row.updates[static_cast<std::size_t>(i)];
    if (update.dimension == 3) {
      back_through_update<3>(update, adjoint, p, bias);
    } else {
      back_through_update<1>(update, adjoint, p, bias);
    }
  }
}

void release_tape(EkfRun& forward) {
  forward.tape = SmootherTape();
  forward.states = {};
  forward.covariances = {};
}

}  // namespace

SmootherRun smooth_attitude(const SensorLog& log, const AttitudeSetup& setup,
                            const EkfSettings& filter, const SmootherSettings& settings) {
  EkfRun forward = smoother_forward_pass(log, setup, filter, settings, EkfRecording::tape);
  const SmootherTape& tape = forward.tape;
  tape.rewind_to_end();
  const ProcessNoise noise = process_noise(setup, filter);
  const std::size_t rows = log.size();
  SmootherRun out;
  out.heading_sigma_deg.resize(rows);
  // The orientations are smoothed in place: row k's forward estimate is read once, then replaced.
  std::vector<Eigen::Quaterniond>& orientation = forward.device_to_enu;
  Adjoint adjoint;
  RowUpdates row_updates;
  Matrix6d p = Matrix6d::Zero();  // P(k|k) on entry to each row
  Eigen::Vector3d bias = forward.final_gyro_bias_radps;
  for (std::size_t k = rows; k-- > 0;) {
    const auto row = static_cast<std::uint32_t>(k);
    (void)tape.anchored_at(row, p, bias);  // the last row is always anchored
    const Vector6d correction = -(p * adjoint.lambda);
    // u·P^s·u with P^s = P − P·Λ·P and u = (up in device axes, 0): no full P^s is needed.
    Vector6d u = Vector6d::Zero();
    u.head<3>() = orientation[k].conjugate() * Eigen::Vector3d::UnitZ();
    const Vector6d pu = p * u;
    out.heading_sigma_deg[k] =
        reported_heading_sigma_deg(u.dot(pu) - pu.dot(adjoint.big * pu), setup, filter);
    orientation[k] = (orientation[k] * exp_rotation(correction.head<3>())).normalized();
    if (k == 0) out.initial_gyro_bias_radps = bias + correction.tail<3>();
    tape.updates_at(row, row_updates);
    back_through_updates(row_updates, adjoint, p, bias);
    if (k == 0) break;
    // Now p = P(k|k−1) and `bias` the bias of row k−1: step back over the prediction.
    const double dt_s = std::max(0.0, log.t_s[k] - log.t_s[k - 1]);
    const Eigen::Vector3d rate = setup.gyro_radps[k] - bias;
    const Eigen::Matrix3d a = exp_rotation(rate * dt_s).conjugate().toRotationMatrix();
    back_through_prediction(a, dt_s, adjoint);
    covariance_before_prediction(a, dt_s, noise.angle_variance(rate, dt_s),
                                 noise.bias_variance(dt_s), p);
  }
  out.device_to_enu = std::move(orientation);
  release_tape(forward);
  out.forward = std::move(forward);
  return out;
}

SmootherRun smooth_attitude_rts_form(const SensorLog& log, const AttitudeSetup& setup,
                                     const EkfSettings& filter, const SmootherSettings& settings) {
  EkfRun forward = smoother_forward_pass(log, setup, filter, settings, EkfRecording::every_row);
  const std::size_t rows = log.size();
  const ProcessNoise noise = process_noise(setup, filter);
  SmootherRun out;
  std::vector<AttitudeState> states(rows);
  out.heading_sigma_deg.resize(rows);
  states[rows - 1] = forward.states[rows - 1];
  Matrix6d smoothed_p = forward.covariances[rows - 1].unpack();
  out.heading_sigma_deg[rows - 1] = reported_heading_sigma_deg(
      heading_variance_rad2(states[rows - 1], smoothed_p), setup, filter);
  for (std::size_t k = rows - 1; k-- > 0;) {
    const Matrix6d p = forward.covariances[k].unpack();
    const double dt_s = std::max(0.0, log.t_s[k + 1] - log.t_s[k]);
    const PredictedStep step =
        predict_step(forward.states[k], p, setup.gyro_radps[k + 1], dt_s, noise);
    Matrix6d gain;  // C_k
    gain.noalias() = step.cross * spd_inverse(step.covariance);
    states[k] = inject(forward.states[k], gain * difference(states[k + 1], step.state));
    const Matrix6d change = gain * (smoothed_p - step.covariance);
    smoothed_p = p;
    smoothed_p.noalias() += change * gain.transpose();
    out.heading_sigma_deg[k] =
        reported_heading_sigma_deg(heading_variance_rad2(states[k], smoothed_p), setup, filter);
  }
  out.device_to_enu.reserve(rows);
  for (const AttitudeState& state : states) out.device_to_enu.push_back(state.device_to_enu);
  out.initial_gyro_bias_radps = states.front().gyro_bias_radps;
  release_tape(forward);
  out.forward = std::move(forward);
  return out;
}

}  // namespace divenav
