#pragma once
// The window's background job: one load at a time on a worker thread (reading, processing, and
// preparing everything the views draw), with progress, cancel, and an outcome handed back on
// the GUI thread. Starting a new job drops the outcome of the one running (only the newest
// counts). The GUI thread never computes anything proportional to the dive's length: it only
// swaps in what the job prepared.
#include <QObject>
#include <QString>
#include <QStringList>
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "models/dive_data.hpp"
#include "models/prepared_views.hpp"

template <typename T>
class QFutureWatcher;

namespace divenav::ui {

// What a load job hands back to the GUI thread.
struct LoadOutcome {
  std::shared_ptr<DiveData> data;
  std::shared_ptr<const PreparedViews> views;  // everything the views draw, ready
  QString error;                               // empty on success
  QStringList dive_choices;  // the file holds several dives: one line each, to pick from
  bool cancelled = false;
};

class LoadJob : public QObject {
  Q_OBJECT
 public:
  using Progress = std::function<void(double fraction, std::string stage)>;
  using LoadFunction = std::function<DiveData(const std::atomic<bool>& cancel, const Progress&)>;

  explicit LoadJob(QObject* parent = nullptr);
  ~LoadJob() override;  // cancels and waits for a running job

  // `path` is what the user opened (empty for the demo), given back with the outcome.
  void start(const QString& path, LoadFunction load);
  void cancel();
  [[nodiscard]] bool busy() const;
  [[nodiscard]] const QString& path() const { return path_; }

 signals:
  void progressed(double fraction, const QString& stage);
  void finished(const LoadOutcome& outcome);

 private:
  void on_finished();

  QFutureWatcher<LoadOutcome>* watcher_;
  std::shared_ptr<std::atomic<bool>> cancel_flag_;
  unsigned id_ = 0;
  QString path_;
};

}  // namespace divenav::ui
