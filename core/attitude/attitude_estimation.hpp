#pragma once
// The orientation suite's public entry point (issue 6): one call estimates the device -> ENU
// orientation of every row of a log with the chosen method, with the heading's standard
// deviation for error ellipses; another gives the per-method headings of the "Kalman
// comparison" view. Methods (one file pair each):
//   strapdown      gyro integration only, bias from the first rest (strapdown.hpp)
//   complementary  strapdown + partial tilt/heading corrections, seed App. C
//   (complementary_filter.hpp) linear-kf      the seed's [heading, rate] Kalman filter, eq. 11,
//   cv::KalmanFilter (heading_kalman.hpp) ekf            3-D error-state EKF with gyro bias and
//   disturbance rejection (ekf_attitude.hpp) smoother       forward EKF + Rauch–Tung–Striebel
//   backward pass, offline (rts_smoother.hpp)
// A log without magnetometer gives headings relative to the start (absolute_heading = false);
// empty IMU cells (multi-rate rows) are held (gyro) or skipped (accelerometer, magnetometer).
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "attitude/attitude_estimate.hpp"
#include "attitude/attitude_setup.hpp"
#include "attitude/complementary_filter.hpp"
#include "attitude/ekf_attitude.hpp"
#include "attitude/heading_kalman.hpp"
#include "attitude/rts_smoother.hpp"
#include "attitude/strapdown.hpp"
#include "io/sensor_log.hpp"

namespace divenav {

struct AttitudeSettings {
  SetupSettings setup;  // declination, measured noise figures, rest detection, magnetometer lag
  RotationStrapdownSettings strapdown;
  ComplementarySettings complementary;
  HeadingKalmanSettings linear_kf;
  EkfSettings ekf;
  SmootherSettings smoother;
};

// Throws std::invalid_argument for a log with fewer than two rows or no accelerometer sample
// at its start.
[[nodiscard]] AttitudeEstimate estimate_attitude(const SensorLog& log, AttitudeMethod method,
                                                 const AttitudeSettings& settings = {});

// Every method's heading on `log`. `already`, when given, is an estimate of one of the methods
// on this same log with these settings (the pipeline's own run): its series is taken as it is,
// not computed a second time, and marked as the reference.
[[nodiscard]] HeadingComparison compare_headings(const SensorLog& log,
                                                 const AttitudeSettings& settings = {},
                                                 const AttitudeEstimate* already = nullptr);

}  // namespace divenav
