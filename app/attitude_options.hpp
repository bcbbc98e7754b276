#pragma once
// Options shared by the attitude sub-commands: --method, --declination, --magnetometer-lag-ms,
// --ekf NAME=VALUE.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "attitude/attitude_estimation.hpp"

namespace divenav::cli {

struct AttitudeOptions {
  std::string method = "best";
  double declination_deg = 0.0;
  std::optional<double> magnetometer_lag_ms;  // absent: measured on the log
  std::vector<std::string> ekf_settings;      // NAME=VALUE, for sensitivity studies
};

// Declares the four options on `app` ("all" is a valid --method when `allow_all`).
void declare_attitude_options(CLI::App& app, AttitudeOptions& options, bool allow_all);

// The method(s) --method names; throws std::invalid_argument naming the valid names.
[[nodiscard]] std::vector<AttitudeMethod> attitude_methods_option(const AttitudeOptions& options,
                                                                  bool allow_all);

// The settings --declination, --magnetometer-lag-ms and --ekf ask for, and the rate sampling the
// log's timing asks for (as `divenav process` uses it). Throws std::invalid_argument for an
// --ekf that names no setting or gives no number.
// The EKF's (and so the smoother's) numeric settings --ekf can change, by name.
[[nodiscard]] std::vector<std::string_view> ekf_setting_names();

[[nodiscard]] AttitudeSettings attitude_settings_options(const AttitudeOptions& options,
                                                         const SensorLog& log);

}  // namespace divenav::cli
