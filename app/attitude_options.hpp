#pragma once
// Options shared by the attitude sub-commands: --method, --declination, --magnetometer-lag-ms.
#include <string>
#include <vector>

#include "arguments.hpp"
#include "attitude/attitude_estimation.hpp"

namespace divenav::cli {

// Parses --method NAME (or "best", "all" when `allow_all`); throws std::invalid_argument naming
// the valid names.
[[nodiscard]] std::vector<AttitudeMethod> attitude_methods_option(const Arguments& args,
                                                                  bool allow_all);

// --declination DEG and --magnetometer-lag-ms MS (absent: measured on the log), and the rate
// sampling the log's timing asks for (as `divenav process` uses it).
[[nodiscard]] AttitudeSettings attitude_settings_options(const Arguments& args,
                                                         const SensorLog& log);

}  // namespace divenav::cli
