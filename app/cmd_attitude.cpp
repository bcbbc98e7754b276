// divenav attitude LOG: the orientation of every row by one method, and the per-method headings
// of the "Kalman comparison" view.
//   OUT/attitude.csv   t,qw,qx,qy,qz,heading_deg,heading_sigma_deg
//   OUT/headings.csv   the comparison's headings and σ (track/heading_comparison_io.hpp, the
//                      same file as `divenav process --headings` writes)
#include <cstdio>
#include <filesystem>

#include "attitude/attitude_estimation.hpp"
#include "attitude_options.hpp"
#include "command_registry.hpp"
#include "io/file_text.hpp"
#include "io/log_reader.hpp"
#include "io/number_format.hpp"
#include "track/heading_comparison_io.hpp"

namespace divenav::cli {
namespace {

struct AttitudeCommandOptions {
  std::filesystem::path log;
  std::optional<std::filesystem::path> out;
  AttitudeOptions attitude;
};

void declare(CLI::App& app, AttitudeCommandOptions& o) {
  app.add_option("LOG", o.log, "the sensor log")->required()->type_name("FILE");
  app.add_option("--out", o.out, "write DIR/attitude.csv and DIR/headings.csv")->type_name("DIR");
  declare_attitude_options(app, o.attitude, false);
}

std::string attitude_csv(const SensorLog& log, const AttitudeEstimate& estimate) {
  std::string out = "t,qw,qx,qy,qz,heading_deg,heading_sigma_deg\n";
  out.reserve(out.size() + log.size() * 90);
  for (std::size_t i = 0; i < log.size(); ++i) {
    const Eigen::Quaterniond& q = estimate.device_to_enu[i];
    append_fixed(out, log.t_s[i], 6);
    for (const double value : {q.w(), q.x(), q.y(), q.z()}) {
      out += ',';
      append_number(out, value, 9);
    }
    out += ',';
    append_fixed(out, estimate.heading_deg[i], 3);
    out += ',';
    append_fixed(out, estimate.heading_sigma_deg[i], 3);
    out += '\n';
  }
  return out;
}

void print_summary(const AttitudeEstimate& estimate) {
  std::printf("method: %s\n", std::string(to_string(estimate.method)).c_str());
  std::printf("heading: %s\n", estimate.absolute_heading
                                   ? "absolute (magnetic north + declination)"
                                   : "relative to the initial heading (no usable magnetometer)");
  if (estimate.rest) {
    std::printf("first rest: rows %zu-%zu\n", estimate.rest->begin + 1, estimate.rest->end);
  }
  const Eigen::Vector3d& b0 = estimate.initial_gyro_bias_radps;
  const Eigen::Vector3d& b1 = estimate.final_gyro_bias_radps;
  std::printf("gyro bias: start %.5f %.5f %.5f rad/s, estimated %.5f %.5f %.5f rad/s\n", b0.x(),
              b0.y(), b0.z(), b1.x(), b1.y(), b1.z());
  std::printf("noise: %s\n", describe(estimate.noise).c_str());
  std::printf("magnetometer lag: %.2f ms (%s)\n", estimate.magnetometer_lag.lag_s * 1e3,
              estimate.magnetometer_lag.measured ? "measured on the log" : "not measured");
  for (const std::string& warning : estimate.warnings)
    std::printf("warning: %s\n", warning.c_str());
}

int run_attitude(const AttitudeCommandOptions& o) {
  const AttitudeMethod method = attitude_methods_option(o.attitude, false).front();
  const SensorLog log = read_sensor_log(o.log);
  const AttitudeSettings settings = attitude_settings_options(o.attitude, log);
  const AttitudeEstimate estimate = estimate_attitude(log, method, settings);
  print_summary(estimate);
  if (o.out) {
    const std::filesystem::path& dir = *o.out;
    std::filesystem::create_directories(dir);
    write_file_text(dir / "attitude.csv", attitude_csv(log, estimate));
    write_heading_comparison_csv(dir / "headings.csv", compare_headings(log, settings, &estimate));
    std::printf("wrote %s and %s\n", (dir / "attitude.csv").string().c_str(),
                (dir / "headings.csv").string().c_str());
  }
  return 0;
}

const CommandRegistration kRegistration{
    "attitude",
    make_command("orientation of every row (and the Kalman-comparison headings with --out)",
                 declare, run_attitude)};

}  // namespace
}  // namespace divenav::cli
