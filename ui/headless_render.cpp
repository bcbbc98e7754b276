#include "headless_render.hpp"

#include <QApplication>
#include <QImage>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

#include "app_setup.hpp"
#include "models/dive_loader.hpp"
#include "models/text_format.hpp"
#include "models/view_preparation.hpp"
#include "render/rotation_benchmark.hpp"
#include "render/view_pictures.hpp"

namespace divenav::ui {

namespace {

bool has_display() {
  return std::getenv("DISPLAY") != nullptr;
}

std::shared_ptr<const DiveData> load(const RenderRequest& request) {
  if (request.input == "demo" && !std::filesystem::exists(request.input)) {
    return std::make_shared<const DiveData>(make_demo_dive());
  }
  ProcessSettings settings;
  settings.platform = platform_from_string(request.platform);
  settings.declination_deg = request.declination_deg;
  return std::make_shared<const DiveData>(load_input(request.input, settings));
}

std::vector<ViewId> requested_views(const RenderRequest& request, bool& skipped_3d) {
  std::vector<ViewId> views;
  skipped_3d = false;
  if (request.views.empty()) {
    for (const ViewId view : all_views()) {
      if (needs_display(view) && !has_display()) {
        skipped_3d = true;
        continue;
      }
      views.push_back(view);
    }
    return views;
  }
  for (const std::string& name : request.views) {
    const auto view = view_from_name(name);
    if (!view) {
      throw std::invalid_argument("unknown view '" + name +
                                  "' (views: track3d, plan, depth, heading, signals, summary)");
    }
    if (needs_display(*view) && !has_display()) {
      throw std::invalid_argument(
          "the 3-D view (track3d) needs an X server: Debian's VTK draws through GLX. Run under "
          "xvfb-run -a -s \"-screen 0 1280x1024x24\", or leave track3d out of --views");
    }
    views.push_back(*view);
  }
  return views;
}

int render_pictures(const RenderRequest& request) {
  bool skipped_3d = false;
  const std::vector<ViewId> views = requested_views(request, skipped_3d);
  if (skipped_3d) {
    std::cerr << "divenav render: no X server (DISPLAY unset): the 3-D view is skipped; run under "
                 "xvfb-run for it\n";
  }
  const auto data = load(request);
  const auto prepared = prepare_views(*data);
  const Track& track = data->track;
  ViewState state;
  state.colouring = request.colouring;
  state.depth_exaggeration = request.depth_exaggeration;
  state.ellipse_spacing_s = request.ellipse_spacing_s;
  state.plan_grid = request.plan_grid;
  const double start_s = track.size() ? track.t_s.front() : 0.0;
  const double end_s = track.size() ? track.t_s.back() : 0.0;
  const double cursor_s = start_s + request.cursor_s.value_or((end_s - start_s) / 2.0);
  std::filesystem::create_directories(request.out_dir);
  const QSize size(request.width_px, request.height_px);
  for (const ViewId view : views) {
    const QImage image = view == ViewId::track3d
                             ? render_3d_view(data, state, cursor_s, size, prepared)
                             : render_2d_view(view, data, state, cursor_s, size, prepared);
    const std::filesystem::path path = request.out_dir / (view_name(view) + ".png");
    if (image.isNull() || !image.save(QString::fromStdString(path.string()), "PNG")) {
      throw std::runtime_error("could not write " + path.string());
    }
    std::cout << "wrote " << path.string() << " (" << image.width() << "x" << image.height()
              << ")\n";
  }
  return 0;
}

int benchmark(const RenderRequest& request) {
  if (!has_display()) {
    throw std::invalid_argument(
        "--benchmark-rotate measures the on-screen 3-D view: it needs an X "
        "server (run under xvfb-run -a -s \"-screen 0 1280x1024x24\")");
  }
  const auto data = load(request);
  RotationBenchmarkSettings settings;
  settings.size = QSize(request.width_px, request.height_px);
  settings.frames = request.benchmark_frames;
  settings.level_of_detail = request.level_of_detail;
  settings.still_frames = request.still_frames;
  const RotationBenchmarkResult r = run_rotation_benchmark(data, settings);
  std::printf("rotation benchmark: %d frames at %dx%d, level of detail %s\n", r.frames,
              r.size.width(), r.size.height(),
              !request.level_of_detail ? "off"
              : request.still_frames   ? "still picture"
                                       : "on (dragging)");
  std::printf("  track samples %zu, polyline vertices drawn %zu, rendered at %dx%d\n",
              r.track_points, r.drawn_points, r.render_size.width(), r.render_size.height());
  std::printf("  mean %.1f fps, median frame %.1f ms, slowest %.1f ms\n", r.mean_fps,
              r.median_frame_ms, r.slowest_frame_ms);
  return 0;
}

}  // namespace

int render_headless(const RenderRequest& request) {
  // Pictures of the 2-D views need no display: Qt's offscreen platform draws them identically
  // with or without an X server. The benchmark measures the real on-screen widget instead.
  if (!request.benchmark_rotate && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  set_default_surface_format();
  static int argc = 1;
  static char name[] = "divenav";
  static char* argv[] = {name, nullptr};
  QApplication application(argc, argv);
  set_application_identity();
  return request.benchmark_rotate ? benchmark(request) : render_pictures(request);
}

}  // namespace divenav::ui
