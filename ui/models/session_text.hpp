#pragma once
// The text of a DiveNav session (project file, JSON; docs/formats.md): written from a dive and
// its view, and read back into what it says — no file is touched and nothing is simulated, so
// this part is Qt-free and fuzzed on its own (tests/fuzz/fuzz_session_text.cpp).
#include <filesystem>
#include <string>
#include <string_view>

#include "models/dive_data.hpp"
#include "models/view_state.hpp"

namespace divenav::ui {

inline constexpr int kSessionFormatVersion = 1;

// What a session holds beyond the dive: the plan being edited (divenav-plan JSON text, read
// back into DiveData::plan_json) and, for an autosave, when it was written.
struct SessionExtras {
  std::string plan_json;
  std::string autosaved_utc;  // ISO 8601; empty for a session the user saved
};

// The session's text; `session_path` makes the input path relative too (for moved folders).
[[nodiscard]] std::string session_json(const DiveData& data, const ViewState& view,
                                       const std::filesystem::path& session_path,
                                       const SessionExtras& extras = {});

// What the session's text says, and nothing more: no file is read, the demo is not simulated
// (what read_session_text adds). InputError (file, line, column) for a malformed session.
struct SessionContent {
  DiveData data;
  std::string relative_path;  // the input log's path relative to the session's folder
};
[[nodiscard]] SessionContent parse_session_text(std::string_view text,
                                                const std::filesystem::path& path);

}  // namespace divenav::ui
