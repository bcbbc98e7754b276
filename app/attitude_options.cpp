#include "attitude_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <charconv>
#include <utility>

#include <cmath>
#include <stdexcept>

#include "option_helpers.hpp"

namespace divenav::cli {
namespace {

// The settings a sensitivity study or a leave-one-trial-out tuning varies
// (scripts/broad_leave_one_out.sh); the others are structural (gates, intervals, timeouts).
constexpr std::array<std::pair<std::string_view, double EkfSettings::*>, 6> kEkfSettings{{
    {"accel_motion_mps2", &EkfSettings::accel_motion_mps2},
    {"accel_excess_gain", &EkfSettings::accel_excess_gain},
    {"mag_heading_sigma_deg", &EkfSettings::mag_heading_sigma_deg},
    {"compass_floor_deg", &EkfSettings::compass_floor_deg},
    {"mag_recovery_s", &EkfSettings::mag_recovery_s},
    {"gyro_scale_error", &EkfSettings::gyro_scale_error},
}};

void apply_ekf_setting(const std::string& assignment, EkfSettings& ekf) {
  const auto equals = assignment.find('=');
  const std::string_view name = std::string_view(assignment).substr(0, equals);
  for (const auto& [known, member] : kEkfSettings) {
    if (equals == std::string::npos || name != known) continue;
    double value = 0.0;
    const char* first = assignment.data() + equals + 1;
    const char* last = assignment.data() + assignment.size();
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last || !std::isfinite(value)) {
      throw std::invalid_argument(
          fmt::format("--ekf {}: '{}' is not a number", known, std::string_view(first, last)));
    }
    ekf.*member = value;
    return;
  }
  throw std::invalid_argument(fmt::format("--ekf '{}': expected NAME=VALUE with NAME one of {}",
                                          assignment, fmt::join(ekf_setting_names(), ", ")));
}

}  // namespace

std::vector<std::string_view> ekf_setting_names() {
  std::vector<std::string_view> names;
  for (const auto& setting : kEkfSettings) names.push_back(setting.first);
  return names;
}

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
  add_repeated(app, "--ekf", options.ekf_settings,
               fmt::format("change one setting of the EKF and smoother (repeatable): {}",
                           fmt::join(ekf_setting_names(), ", ")),
               "NAME=VALUE");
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
  for (const std::string& assignment : options.ekf_settings) {
    apply_ekf_setting(assignment, settings.ekf);
  }
  return settings;
}

}  // namespace divenav::cli
