// divenav noise LOG [--out DIR] [--static]: Allan-derived noise figures of a static stretch.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "command_registry.hpp"
#include "io/log_reader.hpp"
#include "signal/noise_report.hpp"

namespace divenav::cli {
namespace {

struct NoiseOptions {
  std::filesystem::path log;
  std::optional<std::filesystem::path> out;
  NoiseSettings settings;
};

void declare(CLI::App& app, NoiseOptions& o) {
  app.add_option("LOG", o.log, "the sensor log")->required()->type_name("FILE");
  app.add_option("--out", o.out, "write DIR/allan.csv (curves and fitted lines) and DIR/noise.json")
      ->type_name("DIR");
  app.add_flag("--static", o.settings.whole_log_static,
               "take the whole log as static (default: its longest rest segment)");
  app.add_option("--min-static", o.settings.min_static_s,
                 "shortest static stretch accepted, in seconds")
      ->type_name("S")
      ->check(CLI::NonNegativeNumber);
}

int run_noise(const NoiseOptions& o) {
  const SensorLog log = read_sensor_log(o.log);
  const NoiseFigures noise = measure_noise(log, o.settings);
  std::cout << format_noise_table(noise);
  if (const auto& out = o.out) {
    std::filesystem::create_directories(*out);
    write_noise_files(noise, *out);
    std::cout << "wrote " << (*out / "allan.csv").string() << " and "
              << (*out / "noise.json").string() << "\n";
  }
  return 0;
}

const CommandRegistration kRegistration{
    "noise",
    make_command("Allan-deviation noise figures of a static stretch of a log", declare, run_noise)};

}  // namespace
}  // namespace divenav::cli
