// libFuzzer target: a Sensor Logger zip as the phone exports it (core/formats/file_bundle +
// sensor_logger): the zip container itself is mutated. Any input must either parse or throw
// InputError (file:line:column); anything else (a crash, another exception, a sanitizer report, a
// hang) is a bug. Only the parser runs: ./run.sh fuzz.
#include <cstddef>
#include <cstdint>

#include "formats/sensor_logger.hpp"
#include "io/input_error.hpp"
#include "reader_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = divenav::fuzz::text_of(data, size);
  try {
    const auto bundle = divenav::FileBundle::from_zip_bytes(std::string(text), "fuzz.zip");
    if (divenav::looks_like_sensor_logger(*bundle)) {
      (void)divenav::read_sensor_logger(*bundle, "fuzz.zip");
    }
  } catch (const divenav::InputError&) {
  }
  return 0;
}
