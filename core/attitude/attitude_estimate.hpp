#pragma once
// What an orientation method returns (attitude/attitude_estimation.hpp runs them): the device ->
// ENU orientation of every row with its heading and the heading's standard deviation, and the
// per-method headings of the "Kalman comparison" view. Kept apart from the methods so that the
// pipeline's result (pipeline/process.hpp) carries it without the filters' headers.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "attitude/field_reference.hpp"
#include "attitude/imu_noise.hpp"
#include "attitude/magnetometer_lag.hpp"
#include "attitude/rest_segment.hpp"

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
  std::optional<RestRows> rest;           // first rest segment
  FieldReference reference;               // gravity and field the tests compare with
  MagnetometerLag magnetometer_lag;       // compensated magnetometer delay
  std::vector<unsigned char> accel_used;  // per row; empty for strapdown
  std::vector<unsigned char> mag_used;    // per row; empty for strapdown
  std::vector<std::string> warnings;
};

// One heading series of the "Kalman comparison" view.
struct HeadingSeries {
  std::string name;  // "gyro", "compass", "complementary", "linear-kf", "ekf", "smoother"
  std::vector<double> heading_deg;  // per row; NaN where the method has none (compass disturbed)
  std::vector<double> sigma_deg;
  // The series the others are drawn against: the method the pipeline's track uses.
  bool reference = false;
};

struct HeadingComparison {
  std::vector<double> t_s;
  bool absolute_heading = false;
  std::vector<HeadingSeries> series;  // in the order of the names above
  [[nodiscard]] const HeadingSeries* find(std::string_view name) const;
};

}  // namespace divenav
