// divenav convert: an IMU input (phone recording, x-io CSV, DiveNav CSV) to the native log, so a
// recording can be checked by eye and reprocessed.
#include <filesystem>
#include <iostream>

#include "command_registry.hpp"
#include "formats/dive_file_reader.hpp"
#include "io/log_writer.hpp"

namespace divenav::cli {
namespace {

struct ConvertOptions {
  std::filesystem::path input;
  std::filesystem::path out;
  std::size_t dive = 1;
};

void declare(CLI::App& app, ConvertOptions& o) {
  app.add_option("INPUT", o.input, "a Sensor Logger or phyphox folder/zip, an x-io or DiveNav CSV")
      ->required()
      ->type_name("FILE");
  app.add_option("--out", o.out, "the native log to write")->required()->type_name("LOG.csv");
  app.add_option("--dive", o.dive, "which dive of a multi-dive file (1-based)")
      ->check(CLI::PositiveNumber)
      ->type_name("N");
  app.footer("The log keeps the rows' sensors, the GPS fixes and the recording's start time.");
}

int run_convert(const ConvertOptions& o) {
  if (std::filesystem::exists(o.out) && std::filesystem::equivalent(o.input, o.out)) {
    throw std::invalid_argument("--out must not be the input (inputs are never modified)");
  }
  const SensorLog log = load_sensor_log(o.input, o.dive);
  write_sensor_log(o.out, log);
  std::cout << "converted " << o.input.string() << ": " << log.size() << " rows, "
            << log.duration_s() << " s, " << log.fixes.size() << " fixes -> " << o.out.string()
            << "\n";
  for (const auto& warning : log.warnings) std::cout << "warning: " << warning << "\n";
  return 0;
}

const CommandRegistration kRegistration{
    "convert", make_command("write an IMU input (phone logger, x-io, DiveNav CSV) as a native log",
                            declare, run_convert)};

}  // namespace
}  // namespace divenav::cli
