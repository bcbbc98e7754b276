#pragma once
// The picture `divenav --screenshot` saves: taken once every shown view has drawn the loaded
// dive (or, with a plan alone, once the planner has evaluated it) and the window has settled.
//
// Every wait is a continuation on the application's own event loop, never a nested QEventLoop:
// the views finish their layout in queued calls (e.g. the depth chart re-scales its ticks after
// the layout that changed its plot, DepthProfileView), and a nested loop run from inside the
// queued call that found the views drawn did not deliver them (only timers fired), so the
// picture showed the charts' transitional ticks, elided to "…" (issue 12).
#include <QImage>
#include <QObject>
#include <QString>

class QTimer;

namespace divenav::ui {

class DrawWatch;
class MainWindow;
class StallWatch;

// When things happened, in seconds after the start (the StallWatch's clock).
struct ScreenshotTimes {
  double loaded_s = 0.0;  // the dive loaded (0 with a plan alone)
  double drawn_s = 0.0;   // every shown view had drawn it
};

class WindowScreenshot : public QObject {
  Q_OBJECT
 public:
  // A view that has not drawn this long after the dive loaded counts as broken.
  static constexpr int kDrawTimeout_ms = 30000;
  // After the views drew: for their queued re-layouts and the repaint they cause.
  static constexpr int kSettle_ms = 300;

  WindowScreenshot(MainWindow& window, const StallWatch& stalls);

  // Take the picture once the next dive loaded has been drawn by every shown view.
  void after_dive_drawn();
  // Take the picture once the plan opened has been evaluated (the planning mode on a plan alone).
  void after_plan_evaluated();

 signals:
  void taken(const QImage& image, const ScreenshotTimes& times);
  void failed(const QString& reason);

 private:
  void on_load_finished(bool ok);
  void settle_then_take();
  void take();

  MainWindow& window_;
  const StallWatch& stalls_;
  DrawWatch* watch_ = nullptr;
  QTimer* deadline_ = nullptr;
  ScreenshotTimes times_;
};

}  // namespace divenav::ui
