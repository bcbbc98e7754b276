#pragma once
// What every attitude method needs before its first step, worked out once from the log: the
// gyro with empty cells held, the first rest segment and what it tells (gyro bias, noise figures,
// reference gravity and field, initial attitude), and whether headings can be absolute.
#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "attitude/field_reference.hpp"
#include "attitude/imu_noise.hpp"
#include "attitude/magnetometer_lag.hpp"
#include "attitude/rest_segment.hpp"
#include "io/sensor_log.hpp"

namespace divenav {

struct SetupSettings {
  double declination_deg = 0.0;  // east of true north; 0 = headings relative to magnetic north
  // Measured noise figures (Allan deviation, signal branch). When absent they are estimated on
  // the first rest segment, and without one `default_noise` is used.
  std::optional<ImuNoise> measured_noise;
  ImuNoise default_noise;
  RestDetectionSettings rest;
  double initial_window_s = 0.5;  // without a rest at the start: average this long for the start
  double max_rest_start_s = 2.0;  // a rest segment that begins later than this is not the start
  // The magnetometer's delay behind the gyro (s): nullopt = measure it on the log
  // (magnetometer_lag.hpp), a value = use it (0 switches the compensation off).
  std::optional<double> magnetometer_lag_s;
  MagnetometerLagSettings lag;
  // The gyro bias was already removed (the pipeline's device calibration, estimated once over
  // every rest of the log): the setup starts from a zero residual bias with this 1σ (rad/s)
  // instead of estimating it again on the first rest.
  std::optional<double> removed_gyro_bias_sigma_radps;
  // The disturbance test's reference is the start's field unless that differs from the whole
  // log's robust median by more than these (the start was disturbed: the median is used).
  DisturbanceGateSettings reference_check;
  // The geomagnetic model's dip at the site (deg), when known: a log whose own dip differs by
  // more than reference_check.dip_tolerance_deg is warned about.
  std::optional<double> model_dip_deg;
};

// Move-only: `gyro_radps` views either the log's column (nothing to hold: no copy, which
// matters on long logs) or the setup's own storage. A setup must not outlive its log.
struct AttitudeSetup {
  AttitudeSetup() = default;
  AttitudeSetup(AttitudeSetup&&) = default;
  AttitudeSetup& operator=(AttitudeSetup&&) = default;
  AttitudeSetup(const AttitudeSetup&) = delete;
  AttitudeSetup& operator=(const AttitudeSetup&) = delete;

  std::span<const Eigen::Vector3d> gyro_radps;     // held: no NaN
  std::span<const Eigen::Vector3d> mag_uT;         // the log's field (NaN where not sampled)
  std::vector<Eigen::Vector3d> held_gyro_storage;  // when the log's gyro has empty cells
  MagnetometerLag mag_lag;  // the filters compensate this lag (LagCompensator) when positive
  std::vector<unsigned char> still;  // per row: in a still window (rest_segment.hpp)
  std::optional<RestRows> rest;      // first rest segment
  FieldReference reference;          // from the rest (or the initial window)
  ImuNoise noise;                    // the figures every filter uses
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  double gyro_bias_sigma_radps = 0.01;                                   // uncertainty of that bias
  Eigen::Quaterniond initial_attitude = Eigen::Quaterniond::Identity();  // at row 0
  bool initial_from_rest = false;  // the initial attitude is a rest average at row 0
  bool absolute_heading = false;   // magnetometer present: heading from magnetic north
  double declination_deg = 0.0;
  double median_interval_s = 0.0;  // of the rows (SensorLog::median_interval_s, worked out once)
  std::vector<std::string> warnings;
};

// Throws std::invalid_argument for a log with fewer than two rows.
[[nodiscard]] AttitudeSetup prepare_attitude_setup(const SensorLog& log,
                                                   const SetupSettings& settings = {});

}  // namespace divenav
