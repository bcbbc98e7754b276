#include "window/stall_watch.hpp"

#include <QTimer>

namespace divenav::ui {

StallWatch::StallWatch(QObject* parent) : QObject(parent), timer_(new QTimer(this)) {
  timer_->setTimerType(Qt::PreciseTimer);
  timer_->setInterval(kBeatInterval_ms);
  connect(timer_, &QTimer::timeout, this, &StallWatch::beat);
  clock_.start();
  timer_->start();
}

double StallWatch::elapsed_ms() const {
  return static_cast<double>(clock_.nsecsElapsed()) / 1e6;
}

void StallWatch::beat() {
  const double now_ms = elapsed_ms();
  const double stall_ms = now_ms - last_beat_ms_ - kBeatInterval_ms;
  if (stall_ms > longest_ms_) {
    longest_ms_ = stall_ms;
    longest_end_ms_ = now_ms;
  }
  last_beat_ms_ = now_ms;
}

}  // namespace divenav::ui
