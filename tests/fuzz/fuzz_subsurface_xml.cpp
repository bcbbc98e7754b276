// libFuzzer target: the Subsurface XML reader (core/formats/subsurface_xml). Any input must either
// parse or throw InputError (file:line:column); anything else (a crash, another exception, a
// sanitizer report, a hang) is a bug. Only the parser runs: ./run.sh fuzz.
#include <cstddef>
#include <cstdint>

#include "formats/subsurface_xml.hpp"
#include "io/input_error.hpp"
#include "reader_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = divenav::fuzz::text_of(data, size);
  try {
    (void)divenav::parse_subsurface_xml(text, "fuzz.ssrf");
  } catch (const divenav::InputError&) {
  }
  return 0;
}
