// libFuzzer target: the session (project file) reader, ui/models/session_text — the Qt-free part
// of the window's session files: the JSON, the settings, the view, the embedded track CSV and
// summary. Any input must either parse or throw InputError (file:line:column); anything else (a
// crash, another exception, a sanitizer report, a hang) is a bug. Only the parser runs:
// ./run.sh fuzz.
#include <cstddef>
#include <cstdint>

#include "io/input_error.hpp"
#include "models/session_text.hpp"
#include "reader_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = divenav::fuzz::text_of(data, size);
  try {
    (void)divenav::ui::parse_session_text(text, "fuzz.divenav");
  } catch (const divenav::InputError&) {
  }
  return 0;
}
