#pragma once
// `divenav render`, Qt-free for app/: each view of a dive as a PNG, or the 3-D rotation frame
// rate benchmark. Options are parsed by app/cmd_render.cpp.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace divenav::ui {

struct RenderRequest {
  std::string input;  // a log, a track.csv, a session, or "demo"
  std::filesystem::path out_dir;
  int width_px = 1280;
  int height_px = 800;
  std::vector<std::string> views;  // empty: all views
  std::string colouring = "mode";
  std::optional<double> depth_exaggeration;
  double ellipse_spacing_s = 60.0;
  std::string plan_grid = "metres";
  std::optional<double> cursor_s;  // seconds from the start; unset: half-way
  std::string platform = "diver";
  std::optional<double> declination_deg;
  // Benchmark instead of pictures.
  bool benchmark_rotate = false;
  int benchmark_frames = 120;
  bool level_of_detail = true;
  bool still_frames = false;  // time the still picture (no drag): what a cursor move redraws
};

// Returns the exit code; throws InputError for a bad input and std::invalid_argument for a bad
// request (unknown view, 3-D view asked for without an X server).
int render_headless(const RenderRequest& request);

}  // namespace divenav::ui
