// divenav render: every view of a dive as PNG, without a window (the 2-D views need no
// display; the 3-D view needs an X server, e.g. xvfb-run), or the 3-D rotation frame-rate
// benchmark. Only in builds with the window (DIVENAV_BUILD_UI).
#ifdef DIVENAV_HAS_UI
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "command_registry.hpp"
#include "headless_render.hpp"
#include "option_helpers.hpp"

namespace divenav::cli {
namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string word; std::getline(in, word, ',');) {
    if (!word.empty()) out.push_back(word);
  }
  return out;
}

struct RenderOptions {
  ui::RenderRequest request;
  std::optional<std::filesystem::path> out;
  std::optional<std::string> size;
  std::optional<std::string> views;
  bool no_lod = false;
};

void declare(CLI::App& app, RenderOptions& o) {
  ui::RenderRequest& r = o.request;
  app.add_option("INPUT", r.input, "a log, a track.csv, a session, or `demo`")
      ->required()
      ->type_name("FILE");
  app.add_option("--out", o.out, "folder for the PNG files (required unless --benchmark-rotate)")
      ->type_name("DIR");
  app.add_option("--size", o.size,
                 "picture size in pixels, 64..8192 each (default 1280x800; 1000x800 for the "
                 "benchmark)")
      ->type_name("WxH");
  app.add_option("--views", o.views,
                 "comma-separated subset of track3d,plan,depth,heading,signals,summary "
                 "(default: all)")
      ->type_name("VIEW,...");
  app.add_option("--colour-by", r.colouring, "what the track's colour shows")
      ->check(CLI::IsMember({"mode", "time", "speed", "uncertainty"}));
  app.add_option("--exaggeration", r.depth_exaggeration,
                 "vertical exaggeration of the 3-D view, 1 or more (default: the view's own)")
      ->type_name("X")
      ->check(CLI::Range(1.0, 1e6));
  app.add_option("--ellipse-every", r.ellipse_spacing_s,
                 "seconds between drawn uncertainty ellipses")
      ->type_name("S")
      ->check(CLI::PositiveNumber);
  app.add_option("--grid", r.plan_grid, "the plan view's grid")
      ->check(CLI::IsMember({"metres", "latlon"}));
  app.add_option("--cursor", r.cursor_s,
                 "cursor time in seconds from the start (default: half-way)")
      ->type_name("S");
  add_platform_option(app, r.platform, "what carried the device (when INPUT is a log)");
  add_declination_option(app, r.declination_deg, " (when INPUT is a log)");
  app.add_flag("--benchmark-rotate", r.benchmark_rotate,
               "time the 3-D view's rotation instead of writing pictures");
  app.add_option("--frames", r.benchmark_frames, "frames the benchmark renders")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  app.add_flag("--no-lod", o.no_lod, "benchmark without the level-of-detail reduction");
  app.add_flag("--still", r.still_frames,
               "benchmark the still picture (what a cursor move redraws), not the drag");
  app.footer(
      "The 2-D views need no display; track3d and the benchmark need an X server\n"
      "(xvfb-run -a -s \"-screen 0 1280x1024x24\").");
}

int run_render(const RenderOptions& o) {
  ui::RenderRequest request = o.request;
  if (!request.benchmark_rotate) {
    if (!o.out) throw std::invalid_argument("--out DIR is required");
    request.out_dir = *o.out;
  }
  if (const auto& size = o.size) {
    char x = 0;
    if (std::sscanf(size->c_str(), "%d%c%d", &request.width_px, &x, &request.height_px) != 3 ||
        (x != 'x' && x != 'X') || request.width_px < 64 || request.height_px < 64 ||
        request.width_px > 8192 || request.height_px > 8192) {
      throw std::invalid_argument("--size needs WIDTHxHEIGHT in pixels (64..8192), e.g. 1280x800");
    }
  } else if (request.benchmark_rotate) {
    request.width_px = 1000;
    request.height_px = 800;
  }
  if (const auto& views = o.views) request.views = split_list(*views);
  request.level_of_detail = !o.no_lod;
  return ui::render_headless(request);
}

const CommandRegistration kRegistration{
    "render", make_command("write every view as PNG, without a window (or benchmark 3-D rotation)",
                           declare, run_render)};

}  // namespace
}  // namespace divenav::cli
#endif
