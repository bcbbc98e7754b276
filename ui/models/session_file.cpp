#include "models/session_file.hpp"

#include <QSaveFile>
#include <stdexcept>

#include "formats/dive_file_reader.hpp"
#include "io/input_error.hpp"
#include "io/log_reader.hpp"
#include "sim/simulator.hpp"

namespace divenav::ui {

namespace {

// The raw log again, for the signals view; a note instead when it has moved or changed.
void reattach_log(DiveData& data, const std::filesystem::path& session_path,
                  const std::string& relative) {
  std::filesystem::path log_path = data.input_path;
  if (!std::filesystem::exists(log_path) && !relative.empty()) {
    log_path = session_path.parent_path() / relative;
  }
  if (!std::filesystem::exists(log_path)) {
    data.notes.push_back("input log " + data.input_path.string() +
                         " not found: raw signals are not available (the track and summary are "
                         "from the session)");
    return;
  }
  try {
    // Any IMU format (phone loggers too), converted as when it was first opened.
    data.log = std::make_shared<const SensorLog>(load_sensor_log(log_path, data.dive_number));
    data.input_path = std::filesystem::absolute(log_path);
    data.truth = truth_beside(log_path);
  } catch (const InputError& error) {
    data.notes.push_back(std::string("input log unreadable, raw signals not available: ") +
                         error.what());
  }
}

}  // namespace

void write_session(const std::filesystem::path& path, const DiveData& data, const ViewState& view,
                   const SessionExtras& extras) {
  const std::string text = session_json(data, view, path, extras);
  QSaveFile file(QString::fromStdString(path.string()));
  if (!file.open(QIODevice::WriteOnly)) {
    throw std::runtime_error("cannot write " + path.string() + ": " +
                             file.errorString().toStdString());
  }
  if (file.write(text.data(), static_cast<qint64>(text.size())) !=
          static_cast<qint64>(text.size()) ||
      !file.commit()) {
    throw std::runtime_error("cannot write " + path.string() + ": " +
                             file.errorString().toStdString());
  }
}

DiveData read_session_text(std::string_view text, const std::filesystem::path& path,
                           const LoadProgress& progress, const std::atomic<bool>* cancel) {
  if (progress) progress(0.2, "reading the saved track");
  SessionContent content = parse_session_text(text, path);
  DiveData& data = content.data;
  if (cancel && cancel->load()) throw ProcessCancelled();
  if (data.demo) {
    if (progress) progress(0.5, "simulating the demo's sensor log again (signals)");
    // The simulator is deterministic: the same recipe gives the same log and truth.
    const DemoInputs fresh = simulate_demo(*data.demo);
    data.log = fresh.log;
    data.truth = fresh.truth;
  }
  if (data.kind == InputKind::sensor_log && !data.input_path.empty()) {
    if (progress) progress(0.4, "reading the input log again (signals, headings)");
    reattach_log(data, path, content.relative_path);
  }
  if (data.log) {
    // The comparison of attitude methods is not stored: it is recomputed from the log.
    if (progress) progress(0.6, "comparing the attitude methods");
    LogHeadings headings = headings_of_log(*data.log, data.settings, cancel);
    data.headings = std::move(headings.headings);
    data.headings_absolute = headings.absolute;
    data.filtered_signals = std::move(headings.filtered_signals);
  }
  return data;
}

}  // namespace divenav::ui
