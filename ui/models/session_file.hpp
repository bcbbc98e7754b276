#pragma once
// A DiveNav session (project file, JSON): the input (path of the log, or the demo recipe), how it
// was processed (settings, calibration), what the views looked like, and the results (summary
// and the whole track), so it reopens instantly and even when the log has moved. Written
// atomically (QSaveFile: a crash never leaves half a session); the input log is only ever read.
#include <atomic>
#include <filesystem>
#include <string>
#include <string_view>

#include "models/dive_data.hpp"
#include "models/dive_loader.hpp"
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

// Atomic (QSaveFile). Throws std::runtime_error naming the file and the reason when it cannot
// be written. Safe on a worker thread.
void write_session(const std::filesystem::path& path, const DiveData& data, const ViewState& view,
                   const SessionExtras& extras = {});

// What the session's text says, and nothing more: no file is read, the demo is not simulated
// (what read_session_text adds). InputError (file, line, column) for a malformed session.
struct SessionContent {
  DiveData data;
  std::string relative_path;  // the input log's path relative to the session's folder
};
[[nodiscard]] SessionContent parse_session_text(std::string_view text,
                                                const std::filesystem::path& path);

// The session as the window opens it: parse_session_text, then the demo simulated again or the
// input log read again.
// InputError (file, line, column) for a malformed session. The input log is read again for the
// raw signals when it is still there (a note says so when it is not).
[[nodiscard]] DiveData read_session_text(std::string_view text, const std::filesystem::path& path,
                                         const LoadProgress& progress = {},
                                         const std::atomic<bool>* cancel = nullptr);

}  // namespace divenav::ui
