#include "attitude/ekf_attitude.hpp"

#include <cmath>
#include <limits>

#include "attitude/magnetometer_lag.hpp"
#include "geo/earth_model.hpp"
#include "math/rotation.hpp"

namespace divenav {
namespace {

double square(double x) {
  return x * x;
}

// The per-row decisions and their state: what the filter fuses and when.
class EkfRunner {
 public:
  EkfRunner(const SensorLog& log, const AttitudeSetup& setup, const EkfSettings& settings,
            const std::vector<unsigned char>* mag_allowed)
      : log_(log),
        setup_(setup),
        settings_(settings),
        mag_allowed_(mag_allowed),
        field_test_(setup.reference, settings.gate),
        lag_(setup.absolute_heading ? setup.mag_lag.lag_s : 0.0),
        filter_(AttitudeState{setup.initial_attitude, setup.gyro_bias_radps},
                initial_covariance(setup, settings), process_noise(setup, settings)) {
    const double dt_s = setup.median_interval_s;
    accel_white_mps2_ = setup.noise.accel_noise_mps2_rthz / std::sqrt(dt_s);
    gyro_white_radps_ = setup.noise.gyro_noise_radps_rthz / std::sqrt(dt_s);
    reference_enu_ = field_enu_uT(
        {setup.declination_deg, setup.reference.dip_deg, std::max(setup.reference.field_uT, 1.0)});
    if (settings.zero_rate_updates) still_ = &setup.still;
  }

  EkfRun run(EkfRecording recording);

 private:
  void update_rest(std::size_t row);
  bool fuse_accel(std::size_t row);
  [[nodiscard]] bool due(double last_s, double interval_s, std::size_t row) const {
    return log_.t_s[row] - last_s >= (still_now_ ? settings_.rest_interval_s : interval_s);
  }
  bool fuse_mag(std::size_t row, unsigned char& disturbed);

  const SensorLog& log_;
  const AttitudeSetup& setup_;
  const EkfSettings& settings_;
  const std::vector<unsigned char>* mag_allowed_;
  FieldTest field_test_;
  LagCompensator lag_;
  ErrorStateFilter filter_;
  double accel_white_mps2_ = 0.0;
  double gyro_white_radps_ = 0.0;
  Eigen::Vector3d reference_enu_;
  const std::vector<unsigned char>* still_ = nullptr;  // null: no zero-rate updates
  bool still_now_ = false;  // this row passed the rest test and the zero-rate gate
  double last_disturbed_s_ = -std::numeric_limits<double>::infinity();
  double last_mag_fused_s_ = -std::numeric_limits<double>::infinity();
  double last_accel_fused_s_ = -std::numeric_limits<double>::infinity();
  double last_rest_test_s_ = -std::numeric_limits<double>::infinity();
};

// A still window whose rate also matches the bias is rest: the zero-rate update comes first, so
// that the accelerometer is then fused as pure gravity. At most every rest_interval_s; between
// tests the last answer holds.
void EkfRunner::update_rest(std::size_t row) {
  if (still_ == nullptr || !(*still_)[row] || log_.gyro_radps[row].hasNaN()) {
    still_now_ = false;
    return;
  }
  if (log_.t_s[row] - last_rest_test_s_ < settings_.rest_interval_s) return;
  last_rest_test_s_ = log_.t_s[row];
  still_now_ =
      filter_.update_zero_rate(log_.gyro_radps[row], gyro_white_radps_,
                               settings_.zero_rate_gate_chi2) <= settings_.zero_rate_gate_chi2;
}

bool EkfRunner::fuse_accel(std::size_t row) {
  const Eigen::Vector3d& accel = log_.accel_mps2[row];
  if (accel.hasNaN() || !due(last_accel_fused_s_, settings_.accel_interval_s, row)) return false;
  const double excess = std::abs(accel.norm() - setup_.reference.gravity_mps2);
  if (excess > settings_.gate.accel_tolerance_mps2) return false;
  // At rest the specific force is gravity plus white noise; moving adds the diver's acceleration.
  const double motion_mps2 = still_now_ ? 0.0 : settings_.accel_motion_mps2;
  const double sigma_mps2 = std::sqrt(square(accel_white_mps2_) + square(motion_mps2) +
                                      square(settings_.accel_excess_gain * excess));
  const double sigma_rad = sigma_mps2 / setup_.reference.gravity_mps2;
  // A long run of rejections means the tilt has left what the covariance explains (a gap, a
  // fault): the next plausible sample is fused ungated rather than the filter staying lost.
  const double gate = log_.t_s[row] - last_accel_fused_s_ > settings_.accel_gate_timeout_s
                          ? std::numeric_limits<double>::infinity()
                          : settings_.accel_gate_chi2;
  if (filter_.update_gravity(accel, sigma_rad, gate) > gate) return false;
  last_accel_fused_s_ = log_.t_s[row];
  return true;
}

bool EkfRunner::fuse_mag(std::size_t row, unsigned char& disturbed) {
  if (!setup_.absolute_heading || !log_.has_mag()) return false;
  if (setup_.mag_uT[row].hasNaN()) return false;
  const Eigen::Vector3d mag = lag_.compensate(setup_.mag_uT[row]);
  const double t_s = log_.t_s[row];
  const Eigen::Vector3d up_body =
      filter_.state().device_to_enu.conjugate() * Eigen::Vector3d::UnitZ();
  const bool allowed = mag_allowed_ == nullptr || (*mag_allowed_)[row];
  if (!allowed || !field_test_.undisturbed(mag, up_body)) {
    disturbed = 1;
    last_disturbed_s_ = t_s;
    return false;
  }
  if (t_s - last_disturbed_s_ < settings_.mag_recovery_s) return false;
  if (!due(last_mag_fused_s_, settings_.mag_interval_s, row)) return false;
  const Eigen::Vector3d horizontal = mag - mag.dot(up_body) * up_body;
  const double sigma_rad =
      std::sqrt(square(setup_.noise.mag_noise_uT / std::max(horizontal.norm(), 1e-3)) +
                square(deg_to_rad(settings_.mag_heading_sigma_deg)));
  // A long time without a heading fix means the gate no longer knows what to expect.
  const double gate = t_s - last_mag_fused_s_ > settings_.mag_gate_timeout_s
                          ? std::numeric_limits<double>::infinity()
                          : settings_.mag_gate_chi2;
  if (filter_.update_heading(mag, reference_enu_, sigma_rad, gate) > gate) return false;
  last_mag_fused_s_ = t_s;
  return true;
}

EkfRun EkfRunner::run(EkfRecording recording) {
  const std::size_t rows = log_.size();
  EkfRun out;
  out.device_to_enu.reserve(rows);
  out.accel_fused.assign(rows, 0);
  out.mag_fused.assign(rows, 0);
  out.mag_disturbed.assign(rows, 0);
  out.still.assign(rows, 0);
  if (recording == EkfRecording::none) out.heading_sigma_deg.reserve(rows);
  if (recording == EkfRecording::every_row) {
    out.states.reserve(rows);
    out.covariances.reserve(rows);
  }
  if (recording == EkfRecording::tape) filter_.record_updates(&out.tape);
  for (std::size_t row = 0; row < rows; ++row) {
    if (row > 0) {
      filter_.predict(setup_.gyro_radps[row], std::max(0.0, log_.t_s[row] - log_.t_s[row - 1]));
    }
    lag_.step_by(log_.t_s[row], filter_.last_step_rotation());
    const auto row32 = static_cast<std::uint32_t>(row);
    filter_.set_row(row32);
    update_rest(row);
    out.still[row] = still_now_;
    out.accel_fused[row] = fuse_accel(row);
    out.mag_fused[row] = fuse_mag(row, out.mag_disturbed[row]);
    out.device_to_enu.push_back(filter_.state().device_to_enu);
    switch (recording) {
      case EkfRecording::none:
        out.heading_sigma_deg.push_back(reported_heading_sigma_deg(
            heading_variance_rad2(filter_.state(), filter_.covariance()), setup_, settings_));
        break;
      case EkfRecording::tape:
        if (row32 % SmootherTape::kAnchorSpacing == 0 || row + 1 == rows) {
          out.tape.anchor(row32, filter_.covariance(), filter_.state().gyro_bias_radps);
        }
        break;
      case EkfRecording::every_row:
        out.states.push_back(filter_.state());
        out.covariances.push_back(PackedCovariance::pack(filter_.covariance()));
        break;
    }
  }
  filter_.record_updates(nullptr);
  out.final_gyro_bias_radps = filter_.state().gyro_bias_radps;
  return out;
}

}  // namespace

ProcessNoise process_noise(const AttitudeSetup& setup, const EkfSettings& settings) {
  ProcessNoise noise;
  noise.gyro_noise_radps_rthz = setup.noise.gyro_noise_radps_rthz;
  noise.gyro_bias_walk_radps_rts = setup.noise.gyro_bias_walk_radps_rts;
  noise.gyro_scale_error = settings.gyro_scale_error;
  if (setup.median_interval_s > 0.0)
    noise.gap_threshold_s = settings.gap_intervals * setup.median_interval_s;
  noise.gap_rate_sigma_radps = settings.gap_rate_sigma_radps;
  return noise;
}

double reported_heading_sigma_deg(double variance_rad2, const AttitudeSetup& setup,
                                  const EkfSettings& settings) {
  const double floor_rad = setup.absolute_heading ? deg_to_rad(settings.compass_floor_deg) : 0.0;
  return rad_to_deg(std::sqrt(std::max(0.0, variance_rad2) + floor_rad * floor_rad));
}

Matrix6d initial_covariance(const AttitudeSetup& setup, const EkfSettings& settings) {
  const double tilt = deg_to_rad(setup.initial_from_rest ? settings.initial_tilt_sigma_deg
                                                         : settings.unknown_tilt_sigma_deg);
  // Without a magnetometer the initial heading defines the frame (heading 0): it is exact.
  const double heading =
      !setup.absolute_heading
          ? 0.0
          : deg_to_rad(setup.initial_from_rest ? settings.initial_heading_sigma_deg
                                               : settings.unknown_heading_sigma_deg);
  // Tilt on the two level axes and heading about up, expressed in device axes: P = Rᵀ·D·R.
  const Eigen::Matrix3d r = setup.initial_attitude.toRotationMatrix();
  const Eigen::Vector3d world_sigma2(tilt * tilt, tilt * tilt, heading * heading);
  Matrix6d p = Matrix6d::Zero();
  p.topLeftCorner<3, 3>() = r.transpose() * world_sigma2.asDiagonal() * r;
  p.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * square(setup.gyro_bias_sigma_radps);
  return p;
}

EkfRun run_ekf(const SensorLog& log, const AttitudeSetup& setup, const EkfSettings& settings,
               EkfRecording recording, const std::vector<unsigned char>* mag_allowed) {
  return EkfRunner(log, setup, settings, mag_allowed).run(recording);
}

}  // namespace divenav
