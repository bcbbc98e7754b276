#pragma once
// Frame rate of the 3-D view while the camera turns, measured the way the user sees it: the VTK
// scene rendered in the Qt adapter widget and blitted to the window, one frame per
// `frameSwapped`. Needs an X server (xvfb-run on a headless machine).
#include <QSize>
#include <cstddef>
#include <memory>

#include "models/dive_data.hpp"

namespace divenav::ui {

struct RotationBenchmarkSettings {
  QSize size{1000, 800};
  int frames = 120;             // measured frames (after warm-up)
  int warmup_frames = 10;       // shader compilation, first upload
  bool level_of_detail = true;  // false: every sample at every pixel
  bool still_frames = false;    // the still picture's level of detail, full resolution
};

struct RotationBenchmarkResult {
  int frames = 0;
  double mean_fps = 0.0;
  double median_frame_ms = 0.0;
  double slowest_frame_ms = 0.0;
  std::size_t track_points = 0;  // samples in the track
  std::size_t drawn_points = 0;  // polyline vertices drawn while rotating
  QSize size;
  QSize render_size;  // what VTK rendered while rotating (scaled up to `size` on screen)
};

[[nodiscard]] RotationBenchmarkResult run_rotation_benchmark(
    const std::shared_ptr<const DiveData>& data, const RotationBenchmarkSettings& settings);

}  // namespace divenav::ui
