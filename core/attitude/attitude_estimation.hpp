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

#include "attitude/attitude_setup.hpp"
#include "attitude/complementary_filter.hpp"
#include "attitude/ekf_attitude.hpp"
#include "attitude/heading_kalman.hpp"
#include "attitude/rts_smoother.hpp"
#include "attitude/strapdown.hpp"
#include "io/sensor_log.hpp"

namespace divenav {

enum class AttitudeMethod { strapdown, complementary, linear_kf, ekf, smoother };

// The default of `divenav process`, chosen from docs/benchmarks-attitude.md.
inline constexpr AttitudeMethod kBestAttitudeMethod = AttitudeMethod::smoother;

// "strapdown", "complementary", "linear-kf", "ekf", "smoother".
[[nodiscard]] std::string_view to_string(AttitudeMethod method);
// The names above, and "best" for kBestAttitudeMethod; nullopt for anything else.
[[nodiscard]] std::optional<AttitudeMethod> attitude_method_from_string(std::string_view name);
[[nodiscard]] const std::vector<AttitudeMethod>& all_attitude_methods();
// "strapdown, complementary, linear-kf, ekf, smoother" for usage and error messages.
[[nodiscard]] std::string attitude_method_names();

struct AttitudeSettings {
  SetupSettings setup;  // declination, measured noise figures, rest detection, magnetometer lag
  RotationStrapdownSettings strapdown;
  ComplementarySettings complementary;
  HeadingKalmanSettings linear_kf;
  EkfSettings ekf;
  SmootherSettings smoother;
};

// The rate sampling a log's timing asks for: the mean of the two end rates for instantaneous
// samples (metadata `sample_timing: instantaneous`, the simulator's), the end sample otherwise
// (interval means, the usual IMU output).
[[nodiscard]] RateSampling rate_sampling_for(const SensorLog& log);

struct AttitudeEstimate {
  AttitudeMethod method = kBestAttitudeMethod;
  std::vector<Eigen::Quaterniond> device_to_enu;  // one per log row
  std::vector<double> heading_deg;                // of device_to_enu, [0, 360) (NaN: +x vertical)
  std::vector<double> heading_sigma_deg;          // 1-σ heading uncertainty

  // Diagnostics.
  bool absolute_heading = false;  // false: no usable magnetometer, heading 0 = initial heading
  Eigen::Vector3d initial_gyro_bias_radps = Eigen::Vector3d::Zero();
  // The bias the filter ends with: ekf at the last row, smoother smoothed at the first row.
  Eigen::Vector3d final_gyro_bias_radps = Eigen::Vector3d::Zero();
  ImuNoise noise;                         // the figures used
  std::optional<RestRows> rest;        // first rest segment
  FieldReference reference;               // gravity and field the tests compare with
  MagnetometerLag magnetometer_lag;       // compensated magnetometer delay
  std::vector<unsigned char> accel_used;  // per row; empty for strapdown
  std::vector<unsigned char> mag_used;    // per row; empty for strapdown
  std::vector<std::string> warnings;
};

// Throws std::invalid_argument for a log with fewer than two rows or no accelerometer sample
// at its start.
[[nodiscard]] AttitudeEstimate estimate_attitude(const SensorLog& log, AttitudeMethod method,
                                                 const AttitudeSettings& settings = {});

// One heading series of the "Kalman comparison" view.
struct HeadingSeries {
  std::string name;  // "gyro", "compass", "complementary", "linear-kf", "ekf", "smoother"
  std::vector<double> heading_deg;  // per row; NaN where the method has none (compass disturbed)
  std::vector<double> sigma_deg;
};

struct HeadingComparison {
  std::vector<double> t_s;
  bool absolute_heading = false;
  std::vector<HeadingSeries> series;  // in the order of the names above
  [[nodiscard]] const HeadingSeries* find(std::string_view name) const;
};

[[nodiscard]] HeadingComparison compare_headings(const SensorLog& log,
                                                 const AttitudeSettings& settings = {});

}  // namespace divenav
