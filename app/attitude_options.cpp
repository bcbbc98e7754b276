#include "attitude_options.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace divenav::cli {

void declare_attitude_options(CLI::App& app, AttitudeOptions& options, bool allow_all) {
  app.add_option("--method", options.method,
                 fmt::format("orientation method: {}, best{}", attitude_method_names(),
                             allow_all ? ", all" : ""))
      ->type_name("NAME");
  app.add_option("--declination", options.declination_deg,
                 "magnetic declination in degrees, east positive")
      ->type_name("DEG");
  app.add_option(
         "--magnetometer-lag-ms", options.magnetometer_lag_ms,
         "magnetometer delay behind the gyro in milliseconds (default: measured on the log)")
      ->type_name("MS");
}

std::vector<AttitudeMethod> attitude_methods_option(const AttitudeOptions& options,
                                                    bool allow_all) {
  const std::string& name = options.method;
  if (allow_all && name == "all") return all_attitude_methods();
  const auto method = attitude_method_from_string(name);
  if (!method) {
    throw std::invalid_argument(fmt::format("unknown attitude method '{}' (one of {}, best{})",
                                            name, attitude_method_names(),
                                            allow_all ? ", all" : ""));
  }
  return {*method};
}

AttitudeSettings attitude_settings_options(const AttitudeOptions& options, const SensorLog& log) {
  AttitudeSettings settings;
  settings.strapdown.timing = log.sample_timing();
  settings.setup.declination_deg = options.declination_deg;
  if (options.magnetometer_lag_ms) {
    settings.setup.magnetometer_lag_s = *options.magnetometer_lag_ms / 1000.0;
  }
  return settings;
}

}  // namespace divenav::cli
