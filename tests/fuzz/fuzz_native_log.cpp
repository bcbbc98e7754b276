// libFuzzer target: the native CSV sensor-log reader (core/io/log_reader). Any input must either
// parse or throw InputError (file:line:column); anything else — a crash, another exception, a
// sanitizer report, a hang — is a bug. Run by `./run.sh fuzz`.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/input_error.hpp"
#include "io/log_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const divenav::SensorLog log = divenav::parse_sensor_log(text, "fuzz.csv");
    if (log.size() < 2) __builtin_trap();  // the reader promises two rows at least
  } catch (const divenav::InputError&) {
  }
  return 0;
}
