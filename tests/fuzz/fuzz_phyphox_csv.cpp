// libFuzzer target: the CSV files of a phyphox export (core/formats/phyphox), one input holding
// them all ("==> NAME <==" lines, reader_input.hpp). Any input must either parse or throw
// InputError (file:line:column); anything else (a crash, another exception, a sanitizer report, a
// hang) is a bug. Only the parser runs: ./run.sh fuzz.
#include <cstddef>
#include <cstdint>

#include "formats/phyphox.hpp"
#include "io/input_error.hpp"
#include "reader_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = divenav::fuzz::text_of(data, size);
  try {
    const auto bundle = divenav::fuzz::bundle_of_members(text);
    if (divenav::looks_like_phyphox(*bundle)) (void)divenav::read_phyphox(*bundle, "fuzz.zip");
  } catch (const divenav::InputError&) {
  }
  return 0;
}
