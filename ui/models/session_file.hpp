#pragma once
// A DiveNav session (project file, JSON): the input (path of the log, or the demo recipe), how it
// was processed (settings, calibration), what the views looked like, and the results (summary
// and the whole track), so it reopens instantly and even when the log has moved. Written
// atomically (QSaveFile: a crash never leaves half a session); the input log is only ever read.
// Its text is session_text's; this adds the files: writing, and the log read again.
#include <atomic>
#include <filesystem>
#include <string_view>

#include "models/dive_loader.hpp"
#include "models/session_text.hpp"

namespace divenav::ui {

// Atomic (QSaveFile). Throws std::runtime_error naming the file and the reason when it cannot
// be written. Safe on a worker thread.
void write_session(const std::filesystem::path& path, const DiveData& data, const ViewState& view,
                   const SessionExtras& extras = {});

// The session as the window opens it: parse_session_text, then the demo simulated again or the
// input log read again.
// InputError (file, line, column) for a malformed session. The input log is read again for the
// raw signals when it is still there (a note says so when it is not).
[[nodiscard]] DiveData read_session_text(std::string_view text, const std::filesystem::path& path,
                                         const LoadProgress& progress = {},
                                         const std::atomic<bool>* cancel = nullptr);

}  // namespace divenav::ui
