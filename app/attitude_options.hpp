#pragma once
// Options shared by the attitude sub-commands: --method, --declination, --magnetometer-lag-ms.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "attitude/attitude_estimation.hpp"

namespace divenav::cli {

struct AttitudeOptions {
  std::string method = "best";
  double declination_deg = 0.0;
  std::optional<double> magnetometer_lag_ms;  // absent: measured on the log
};

// Declares the three options on `app` ("all" is a valid --method when `allow_all`).
void declare_attitude_options(CLI::App& app, AttitudeOptions& options, bool allow_all);

// The method(s) --method names; throws std::invalid_argument naming the valid names.
[[nodiscard]] std::vector<AttitudeMethod> attitude_methods_option(const AttitudeOptions& options,
                                                                  bool allow_all);

// The settings --declination and --magnetometer-lag-ms ask for, and the rate sampling the log's
// timing asks for (as `divenav process` uses it).
[[nodiscard]] AttitudeSettings attitude_settings_options(const AttitudeOptions& options,
                                                         const SensorLog& log);

}  // namespace divenav::cli
