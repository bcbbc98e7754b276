#pragma once
// An event-loop heartbeat: a timer due every few milliseconds on the GUI thread; when a timeout
// comes late, the GUI thread was busy (the window did not answer) for that long. The longest
// such stall is what `divenav --screenshot` reports, and docs/benchmarks-ui.md quotes.
#include <QElapsedTimer>
#include <QObject>

class QTimer;

namespace divenav::ui {

class StallWatch : public QObject {
  Q_OBJECT
 public:
  static constexpr int kBeatInterval_ms = 5;
  explicit StallWatch(QObject* parent = nullptr);

  // The longest gap between two heartbeats beyond the interval, since the start (ms), and
  // when it ended (ms since the start).
  [[nodiscard]] double longest_stall_ms() const { return longest_ms_; }
  [[nodiscard]] double longest_stall_end_ms() const { return longest_end_ms_; }
  [[nodiscard]] double elapsed_ms() const;

 private:
  void beat();

  QTimer* timer_;
  QElapsedTimer clock_;
  double last_beat_ms_ = 0.0;
  double longest_ms_ = 0.0;
  double longest_end_ms_ = 0.0;
};

}  // namespace divenav::ui
