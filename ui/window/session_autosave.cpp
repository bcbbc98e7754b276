#include "window/session_autosave.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QLockFile>
#include <QStandardPaths>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <exception>

namespace divenav::ui {

namespace {

constexpr const char* kAutosaveName = "autosave.divenav";

double interval_from_environment(double fallback_s) {
  bool ok = false;
  const double seconds = qEnvironmentVariable("DIVENAV_AUTOSAVE_S").toDouble(&ok);
  return ok && seconds > 0.0 ? seconds : fallback_s;
}

}  // namespace

QString SessionAutosave::state_directory() {
  const QString given = qEnvironmentVariable("DIVENAV_STATE_DIR");
  if (!given.isEmpty()) return given;
  return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
}

SessionAutosave::SessionAutosave(Source source, QObject* parent, double interval_s)
    : QObject(parent),
      source_(std::move(source)),
      timer_(new QTimer(this)),
      writer_(new QFutureWatcher<QString>(this)) {
  const QDir dir(state_directory());
  QDir().mkpath(dir.path());
  // The first DiveNav running owns autosave.divenav; a lock left by a killed one is stale (its
  // process is gone) and is taken over.
  lock_ = std::make_unique<QLockFile>(dir.filePath("autosave.lock"));
  owns_default_ = lock_->tryLock(0);
  path_ =
      owns_default_
          ? dir.filePath(kAutosaveName)
          : dir.filePath(QString("autosave-%1.divenav").arg(QCoreApplication::applicationPid()));
  timer_->setInterval(static_cast<int>(1000.0 * interval_from_environment(interval_s)));
  connect(timer_, &QTimer::timeout, this, [this] {
    if (dirty_) write_now();
  });
  connect(writer_, &QFutureWatcher<QString>::finished, this, &SessionAutosave::on_written);
}

SessionAutosave::~SessionAutosave() {
  writer_->waitForFinished();
}

std::optional<QDateTime> SessionAutosave::left_over() const {
  if (!owns_default_) return std::nullopt;
  const QFileInfo info(path_);
  if (!info.exists()) return std::nullopt;
  return info.lastModified();
}

void SessionAutosave::set_aside_left_over() {
  const QString aside = QFileInfo(path_).dir().filePath("autosave-declined.divenav");
  QFile::remove(aside);
  QFile::rename(path_, aside);
}

void SessionAutosave::start() {
  active_ = true;
  timer_->start();
}

void SessionAutosave::changed() {
  dirty_ = true;
}

void SessionAutosave::input_changed() {
  dirty_ = true;
  if (active_) write_now();
}

void SessionAutosave::write_now() {
  if (!active_) return;
  if (writer_->isRunning()) {
    again_ = true;
    return;
  }
  dirty_ = false;
  AutosaveSnapshot snapshot = source_();
  snapshot.extras.autosaved_utc =
      QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
  const std::filesystem::path path(path_.toStdString());
  writer_->setFuture(QtConcurrent::run([snapshot = std::move(snapshot), path]() -> QString {
    try {
      write_session(path, *snapshot.data, snapshot.view, snapshot.extras);
    } catch (const std::exception& error) {
      return QString::fromStdString(error.what());
    }
    return QString();
  }));
}

void SessionAutosave::on_written() {
  const QString error = writer_->result();
  if (!error.isEmpty()) {
    emit failed(error);
  } else if (active_) {
    emit saved(path_);
  }
  if (again_ && active_) {
    again_ = false;
    write_now();
  }
}

void SessionAutosave::finish() {
  active_ = false;
  timer_->stop();
  writer_->waitForFinished();  // then nothing is left half-written behind the removal
  QFile::remove(path_);
}

}  // namespace divenav::ui
