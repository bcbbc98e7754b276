// libFuzzer target: the Suunto JSON reader (core/formats/suunto_json). Any input must either parse
// or throw InputError (file:line:column); anything else (a crash, another exception, a sanitizer
// report, a hang) is a bug. Only the parser runs: ./run.sh fuzz.
#include <cstddef>
#include <cstdint>

#include "formats/suunto_json.hpp"
#include "io/input_error.hpp"
#include "reader_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = divenav::fuzz::text_of(data, size);
  try {
    const divenav::DiveFile file = divenav::parse_suunto_json(text, "fuzz.json");
    if (file.dives.empty()) __builtin_trap();  // a Suunto file is one dive
  } catch (const divenav::InputError&) {
  }
  return 0;
}
