#include "render/rotation_benchmark.hpp"

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <QWindow>
#include <algorithm>
#include <numeric>
#include <vector>

#include "scene/track_scene.hpp"
#include "vtk/vtk_view_widget.hpp"

namespace divenav::ui {

namespace {

// Renders one frame and waits until Qt has put it on screen.
double timed_frame_ms(VtkViewWidget& widget) {
  QEventLoop loop;
  QTimer guard;
  guard.setSingleShot(true);
  QObject::connect(&widget, &QOpenGLWidget::frameSwapped, &loop, &QEventLoop::quit);
  QObject::connect(&guard, &QTimer::timeout, &loop, &QEventLoop::quit);
  QElapsedTimer clock;
  clock.start();
  widget.request_render();
  guard.start(5000);
  loop.exec();
  return static_cast<double>(clock.nsecsElapsed()) / 1e6;
}

}  // namespace

RotationBenchmarkResult run_rotation_benchmark(const std::shared_ptr<const DiveData>& data,
                                               const RotationBenchmarkSettings& settings) {
  TrackScene scene;
  scene.set_track(std::shared_ptr<const Track>(data, &data->track),
                  suggested_depth_exaggeration(data->track));
  scene.set_simplify_still_picture(settings.level_of_detail);
  VtkViewWidget widget;
  scene.attach(widget.render_window());
  widget.resize(settings.size);
  widget.show();
  QElapsedTimer waiting;
  waiting.start();
  while (!(widget.windowHandle() && widget.windowHandle()->isExposed()) &&
         waiting.elapsed() < 5000) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  }
  scene.reset_camera();
  timed_frame_ms(widget);  // sizes the renderer, so the LOD tolerance uses the real viewport
  if (settings.level_of_detail && !settings.still_frames) {
    // As the 3-D view does while the user drags: fewer pixels, then a matching level of detail.
    widget.set_interactive(true);
    timed_frame_ms(widget);
    scene.set_interactive(true, 1.0);
  }

  vtkCamera* camera = scene.renderer()->GetActiveCamera();
  const int total = settings.warmup_frames + settings.frames;
  std::vector<double> frame_ms;
  for (int frame = 0; frame < total; ++frame) {
    camera->Azimuth(360.0 / total);
    scene.renderer()->ResetCameraClippingRange();
    const double ms = timed_frame_ms(widget);
    if (frame >= settings.warmup_frames) frame_ms.push_back(ms);
  }
  RotationBenchmarkResult result;
  result.frames = static_cast<int>(frame_ms.size());
  result.size = settings.size;
  result.track_points = data->track.size();
  result.drawn_points = scene.drawn_point_count();
  result.render_size = widget.render_size_px();
  const double total_ms = std::accumulate(frame_ms.begin(), frame_ms.end(), 0.0);
  result.mean_fps = total_ms > 0 ? 1000.0 * frame_ms.size() / total_ms : 0.0;
  std::sort(frame_ms.begin(), frame_ms.end());
  if (!frame_ms.empty()) {
    result.median_frame_ms = frame_ms[frame_ms.size() / 2];
    result.slowest_frame_ms = frame_ms.back();
  }
  return result;
}

}  // namespace divenav::ui
