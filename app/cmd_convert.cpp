// divenav convert: an IMU input (phone recording, x-io CSV, DiveNav CSV) to the native log, so a
// recording can be checked by eye and reprocessed.
#include <iostream>

#include "arguments.hpp"
#include "command_registry.hpp"
#include "formats/dive_file_reader.hpp"
#include "io/log_writer.hpp"

namespace divenav::cli {
namespace {

int run_convert(const std::vector<std::string>& words) {
  const Arguments args(words, {"out", "dive"}, {});
  if (args.positional().empty()) throw std::invalid_argument("give the INPUT to convert");
  if (args.positional().size() > 1) {
    throw std::invalid_argument(
        "give one IMU INPUT (merging a dive computer's file is `divenav process LOG "
        "COMPUTER_FILE`)");
  }
  const auto out = args.value("out");
  if (!out) throw std::invalid_argument("--out LOG.csv is required");
  const long dive = args.integer_or("dive", 1);
  if (dive < 1) throw std::invalid_argument("--dive is 1-based");
  const std::filesystem::path input = args.positional()[0];
  if (std::filesystem::exists(*out) && std::filesystem::equivalent(input, *out)) {
    throw std::invalid_argument("--out must not be the input (inputs are never modified)");
  }
  const SensorLog log = load_sensor_log(input, static_cast<std::size_t>(dive));
  write_sensor_log(*out, log);
  std::cout << "converted " << input.string() << ": " << log.size() << " rows, " << log.duration_s()
            << " s, " << log.fixes.size() << " fixes -> " << *out << "\n";
  for (const auto& warning : log.warnings) std::cout << "warning: " << warning << "\n";
  return 0;
}

const CommandRegistration kRegistration{
    "convert",
    {"write an IMU input (phone logger, x-io, DiveNav CSV) as a native DiveNav log",
     "divenav convert INPUT --out LOG.csv [--dive N]\n"
     "  INPUT: a Sensor Logger or phyphox folder/zip, an x-io or DiveNav CSV. The log keeps the "
     "rows' "
     "sensors, the GPS fixes and the recording's metadata.",
     run_convert}};

}  // namespace
}  // namespace divenav::cli
