#include "attitude_options.hpp"

#include <stdexcept>

namespace divenav::cli {

std::vector<AttitudeMethod> attitude_methods_option(const Arguments& args, bool allow_all) {
  const std::string name = args.value_or("method", "best");
  if (allow_all && name == "all") return all_attitude_methods();
  const auto method = attitude_method_from_string(name);
  if (!method) {
    throw std::invalid_argument("unknown attitude method '" + name + "' (one of " +
                                attitude_method_names() + ", best" + (allow_all ? ", all" : "") +
                                ")");
  }
  return {*method};
}

AttitudeSettings attitude_settings_options(const Arguments& args, const SensorLog& log) {
  AttitudeSettings settings;
  settings.strapdown.timing = log.sample_timing();
  settings.setup.declination_deg = args.number_or("declination", 0.0);
  if (args.value("magnetometer-lag-ms")) {
    settings.setup.magnetometer_lag_s = args.number_or("magnetometer-lag-ms", 0.0) / 1000.0;
  }
  return settings;
}

}  // namespace divenav::cli
