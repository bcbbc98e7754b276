#pragma once
// Method 4: the error-state EKF run over a log — the "when to fuse" half (error_state_filter.hpp
// holds the "how"). Every row: predict with the held gyro; fuse the accelerometer as "up" unless
// its magnitude is far from gravity (the diver's own acceleration) or its innovation fails the
// chi-square gate; fuse the magnetometer as heading unless its field strength or dip is far from
// the reference learned at the start (a magnetic disturbance, then `mag_recovery_s` of clean
// field before trusting it again) or its innovation fails the gate; while the device is still,
// fuse "zero rate" so the gyro bias is learned. Noise comes from the measured figures.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "attitude/attitude_setup.hpp"
#include "attitude/error_state_filter.hpp"
#include "attitude/field_reference.hpp"
#include "attitude/smoother_tape.hpp"
#include "io/sensor_log.hpp"

namespace divenav {

struct EkfSettings {
  // Accelerometer: direction noise = sqrt(white² + motion² + (excess_gain·| |a| − g |)²) / g.
  double accel_motion_mps2 = 0.5;  // unmodelled acceleration always present while moving
  double accel_excess_gain = 1.0;  // how much a magnitude away from g inflates the noise
  double accel_gate_chi2 = 16.0;   // innovation gate (3 axes)
  // Unmodelled acceleration is correlated in time: fusing every sample as if independent would
  // let many biased samples outweigh a clean rest. While moving, fuse at most one sample per
  // interval; at rest every sample (its noise is white).
  double accel_interval_s = 0.1;
  double rest_interval_s = 0.02;  // at rest: white noise, fused at up to 50 Hz
  // Magnetometer heading: noise = sqrt((σ_mag / |m_horizontal|)² + systematic²).
  double mag_heading_sigma_deg = 2.0;  // calibration residuals and local field bends
  double mag_gate_chi2 = 16.0;         // innovation gate (4 σ)
  double mag_gate_timeout_s = 5.0;     // after this long without a heading fix, skip the gate
  double mag_recovery_s = 1.0;         // clean field needed after a disturbance
  double mag_interval_s = 0.1;         // as accel_interval_s, for the heading's systematic part
  // The heading error no amount of compass averaging removes (calibration residual, a local
  // field bend, magnetic north versus the map's): added to the reported σ, not to the filter.
  double compass_floor_deg = 1.5;
  bool zero_rate_updates = true;
  double zero_rate_gate_chi2 = 16.0;  // rate − bias against the gyro's white noise (3 axes)
  double gyro_scale_error = 0.0;      // see ProcessNoise::gyro_scale_error
  // A step longer than this many median intervals is a gap (ProcessNoise::gap_threshold_s).
  double gap_intervals = 3.0;
  double gap_rate_sigma_radps = 0.2;
  // After this long with every gravity sample rejected by the gate, the gate is skipped once:
  // a tilt the covariance no longer explains (as mag_gate_timeout_s for the heading).
  double accel_gate_timeout_s = 5.0;
  // Initial uncertainty when the log starts at rest, and when it does not.
  double initial_tilt_sigma_deg = 1.0;
  double initial_heading_sigma_deg = 3.0;
  double unknown_tilt_sigma_deg = 10.0;
  double unknown_heading_sigma_deg = 30.0;
  DisturbanceGateSettings gate;
};

// What a forward run keeps besides the orientations.
enum class EkfRecording {
  none,       // the filter's heading σ per row (the ekf method)
  tape,       // the smoother's tape, sparse (see SmootherTape); no σ
  every_row,  // every row's state and covariance (the textbook RTS form, for tests)
};

struct EkfRun {
  std::vector<Eigen::Quaterniond> device_to_enu;  // after the updates of each row
  std::vector<double> heading_sigma_deg;          // EkfRecording::none only
  Eigen::Vector3d final_gyro_bias_radps = Eigen::Vector3d::Zero();
  std::vector<unsigned char> accel_fused;     // 1 where the accelerometer was fused
  std::vector<unsigned char> mag_fused;       // 1 where the magnetometer was fused
  std::vector<unsigned char> mag_disturbed;   // 1 where strength or dip failed the test
  std::vector<unsigned char> still;           // 1 where a zero-rate update was made
  SmootherTape tape;                          // EkfRecording::tape (smoother_tape.hpp)
  std::vector<AttitudeState> states;          // EkfRecording::every_row
  std::vector<PackedCovariance> covariances;  // EkfRecording::every_row
};

// The filter's process noise from the setup's figures and the settings.
[[nodiscard]] ProcessNoise process_noise(const AttitudeSetup& setup, const EkfSettings& settings);
// The heading σ to report (deg) for a heading variance of the filter: with the compass floor
// when the heading is absolute.
[[nodiscard]] double reported_heading_sigma_deg(double variance_rad2, const AttitudeSetup& setup,
                                                const EkfSettings& settings);
// The initial covariance (tilt, heading and bias blocks) for the setup.
[[nodiscard]] Matrix6d initial_covariance(const AttitudeSetup& setup, const EkfSettings& settings);

// `mag_allowed` (optional, one flag per row) vetoes magnetometer rows, e.g. the dilated
// disturbance mask of the smoother.
[[nodiscard]] EkfRun run_ekf(const SensorLog& log, const AttitudeSetup& setup,
                             const EkfSettings& settings,
                             EkfRecording recording = EkfRecording::none,
                             const std::vector<unsigned char>* mag_allowed = nullptr);

}  // namespace divenav
