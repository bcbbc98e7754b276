#pragma once
// A synthetic IMU recording with exact orientation truth, for the attitude tests (until the
// simulator of core/sim lands): rest, smooth 3-D motion (turning, pitching, rolling, with a
// zero-mean external acceleration), rest. Rates come from the analytic orientation by a central
// difference, so the truth is exact to ~1e-9 rad; noise and bias are seeded.
#include <Eigen/Geometry>
#include <vector>

#include "eval/orientation_truth.hpp"
#include "io/sensor_log.hpp"

namespace divenav::test {

struct SyntheticAttitudeSettings {
  double rate_hz = 100.0;
  double rest_s = 5.0;
  double motion_s = 60.0;
  double end_rest_s = 5.0;
  double gyro_noise_radps_rthz = 2e-4;
  double accel_noise_mps2_rthz = 3e-3;
  double mag_noise_uT = 0.4;
  Eigen::Vector3d gyro_bias_radps{0.004, -0.003, 0.002};
  double external_accel_mps2 = 0.5;  // amplitude of the diver's own acceleration
  double turn_rate_degps = 6.0;      // mean heading change while moving
  double wobble_deg = 0.0;           // brisk roll/pitch wobble on top (hand-held handling)
  double wobble_hz = 1.2;
  double field_uT = 48.0;
  double dip_deg = 65.0;
  double declination_deg = 0.0;
  double mag_lag_s = 0.0;  // the magnetometer reads the field this late
  bool magnetometer = true;
  unsigned seed = 1;
};

struct SyntheticAttitudeImu {
  SensorLog log;
  OrientationTruth truth;  // device -> ENU, every row scored while moving
};

[[nodiscard]] SyntheticAttitudeImu make_synthetic_attitude_imu(const SyntheticAttitudeSettings& settings = {});

// The analytic orientation the generator follows (device -> ENU).
[[nodiscard]] Eigen::Quaterniond synthetic_attitude_orientation(const SyntheticAttitudeSettings& settings,
                                                       double t_s);

}  // namespace divenav::test
