#pragma once
// The window never loses work (issue 14): the session (the open dive and its view state, the
// plan being edited) is written atomically (QSaveFile, session_file.hpp) to a per-user state
// folder every few seconds while something changed and at once when the input changes. A clean
// exit removes it, so one found at start means the last run did not close cleanly and can be
// offered back. The JSON is made and written on a worker thread: a 2-hour track's text takes
// far more than the 50 ms the GUI thread may spend.
#include <QDateTime>
#include <QObject>
#include <QString>
#include <functional>
#include <memory>
#include <optional>

#include "models/dive_data.hpp"
#include "models/session_file.hpp"
#include "models/view_state.hpp"

class QLockFile;
class QTimer;
template <typename T>
class QFutureWatcher;

namespace divenav::ui {

// What an autosave holds, gathered on the GUI thread (cheap: shared data and small values).
struct AutosaveSnapshot {
  std::shared_ptr<const DiveData> data;
  ViewState view;
  SessionExtras extras;
};

class SessionAutosave : public QObject {
  Q_OBJECT
 public:
  using Source = std::function<AutosaveSnapshot()>;
  // The state folder: $DIVENAV_STATE_DIR when set (tests, portable use), else Qt's per-user
  // AppLocalDataLocation (~/.local/share/DiveNav/DiveNav on Linux).
  [[nodiscard]] static QString state_directory();

  // `interval_s`: how often a modified session is written ($DIVENAV_AUTOSAVE_S overrides).
  explicit SessionAutosave(Source source, QObject* parent = nullptr, double interval_s = 30.0);
  ~SessionAutosave() override;  // waits for a write in flight

  // The file this window autosaves to (one per running DiveNav: a second window started while
  // the first runs writes its own and does not offer the first one's back).
  [[nodiscard]] QString file_path() const { return path_; }
  // An autosave left by a run that did not close cleanly, and when it was written; nullopt when
  // there is none (or another DiveNav is running and owns it).
  [[nodiscard]] std::optional<QDateTime> left_over() const;
  // Set aside the left-over (kept as autosave-declined.divenav), once the user declined it.
  void set_aside_left_over();

  void start();          // begin autosaving (a window opened for a screenshot does not)
  void changed();        // the session changed: written at the next tick
  void input_changed();  // a new input was opened: written now
  void finish();         // a clean exit: the autosave is removed
  [[nodiscard]] bool active() const { return active_; }

 signals:
  void saved(const QString& path);
  void failed(const QString& message);

 private:
  void write_now();
  void on_written();

  Source source_;
  QString path_;
  std::unique_ptr<QLockFile> lock_;
  bool owns_default_ = false;  // this window owns autosave.divenav (no other DiveNav runs)
  QTimer* timer_;
  QFutureWatcher<QString>* writer_;
  bool active_ = false;
  bool dirty_ = false;
  bool again_ = false;  // a write was asked for while one was in flight
};

}  // namespace divenav::ui
