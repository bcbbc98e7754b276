#include "window/load_job.hpp"

#include <QCoreApplication>
#include <QFutureWatcher>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include "io/input_error.hpp"
#include "models/dive_loader.hpp"
#include "models/view_preparation.hpp"
#include "window/step_trace.hpp"

namespace divenav::ui {

LoadJob::LoadJob(QObject* parent)
    : QObject(parent), watcher_(new QFutureWatcher<LoadOutcome>(this)) {
  connect(watcher_, &QFutureWatcher<LoadOutcome>::finished, this, &LoadJob::on_finished);
}

LoadJob::~LoadJob() {
  cancel();
  watcher_->waitForFinished();
}

bool LoadJob::busy() const {
  return watcher_->isRunning();
}

void LoadJob::cancel() {
  if (cancel_flag_) cancel_flag_->store(true);
}

void LoadJob::start(const QString& path, LoadFunction load) {
  if (busy()) cancel();  // its outcome is dropped: only the newest job counts
  const unsigned id = ++id_;
  cancel_flag_ = std::make_shared<std::atomic<bool>>(false);
  path_ = path;
  QPointer<LoadJob> self(this);
  Progress progress = [self, id](double fraction, std::string stage) {
    QMetaObject::invokeMethod(
        qApp,
        [self, id, fraction, stage] {
          if (self && self->id_ == id)
            emit self->progressed(fraction, QString::fromStdString(stage));
        },
        Qt::QueuedConnection);
  };
  const auto flag = cancel_flag_;
  watcher_->setFuture(QtConcurrent::run([load = std::move(load), flag, progress]() -> LoadOutcome {
    LoadOutcome outcome;
    try {
      auto data = [&] {
        const StepTrace step("load job: read and process");
        return std::make_shared<DiveData>(load(*flag, progress));
      }();
      // Everything the views draw, prepared here rather than on the GUI thread.
      progress(0.98, "preparing views");
      const StepTrace step("load job: prepare the views");
      outcome.views = prepare_views(*data, flag.get());
      outcome.data = std::move(data);
    } catch (const SeveralDives& several) {
      for (const std::string& label : several.labels)
        outcome.dive_choices.push_back(QString::fromStdString(label));
    } catch (const ProcessCancelled&) {
      outcome.cancelled = true;
    } catch (const std::exception& error) {
      outcome.error = QString::fromStdString(error.what());
    }
    return outcome;
  }));
}

void LoadJob::on_finished() {
  emit finished(watcher_->result());
}

}  // namespace divenav::ui
