// divenav render: every view of a dive as PNG, without a window (the 2-D views need no
// display; the 3-D view needs an X server, e.g. xvfb-run), or the 3-D rotation frame-rate
// benchmark. Only in builds with the window (DIVENAV_BUILD_UI).
#ifdef DIVENAV_HAS_UI
#include <cstdio>
#include <sstream>

#include "arguments.hpp"
#include "command_registry.hpp"
#include "headless_render.hpp"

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

int run_render(const std::vector<std::string>& words) {
  const Arguments args(words,
                       {"out", "size", "views", "colour-by", "exaggeration", "ellipse-every",
                        "grid", "cursor", "platform", "declination", "frames"},
                       {"benchmark-rotate", "no-lod", "still"});
  if (args.positional().size() != 1)
    throw std::invalid_argument("give exactly one INPUT (or demo)");
  ui::RenderRequest request;
  request.input = args.positional()[0];
  request.benchmark_rotate = args.flag("benchmark-rotate");
  if (!request.benchmark_rotate) {
    const auto out = args.value("out");
    if (!out) throw std::invalid_argument("--out DIR is required");
    request.out_dir = *out;
  }
  if (const auto size = args.value("size")) {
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
  if (const auto views = args.value("views")) request.views = split_list(*views);
  request.colouring = args.value_or("colour-by", "mode");
  if (request.colouring != "mode" && request.colouring != "time" && request.colouring != "speed" &&
      request.colouring != "uncertainty") {
    throw std::invalid_argument("--colour-by is mode, time, speed or uncertainty");
  }
  if (args.value("exaggeration")) {
    request.depth_exaggeration = args.number_or("exaggeration", 1.0);
    if (!(*request.depth_exaggeration >= 1.0))
      throw std::invalid_argument("--exaggeration is 1 or more");
  }
  request.ellipse_spacing_s = args.number_or("ellipse-every", 60.0);
  if (!(request.ellipse_spacing_s > 0.0))
    throw std::invalid_argument("--ellipse-every is seconds > 0");
  request.plan_grid = args.value_or("grid", "metres");
  if (request.plan_grid != "metres" && request.plan_grid != "latlon") {
    throw std::invalid_argument("--grid is metres or latlon");
  }
  if (args.value("cursor")) request.cursor_s = args.number_or("cursor", 0.0);
  request.platform = args.value_or("platform", "diver");
  if (args.value("declination")) request.declination_deg = args.number_or("declination", 0.0);
  request.benchmark_frames = static_cast<int>(args.integer_or("frames", 120));
  request.level_of_detail = !args.flag("no-lod");
  request.still_frames = args.flag("still");
  return ui::render_headless(request);
}

const CommandRegistration kRegistration{
    "render",
    {"write every view as PNG, without a window (or benchmark 3-D rotation)",
     "divenav render INPUT --out DIR [--size WxH] [--views "
     "track3d,plan,depth,heading,signals,summary]\n"
     "       [--colour-by mode|time|speed|uncertainty] [--exaggeration X] [--ellipse-every S]\n"
     "       [--grid metres|latlon] [--cursor S] [--platform P] [--declination DEG]\n"
     "       divenav render INPUT --benchmark-rotate [--size 1000x800] [--frames N] [--no-lod | "
     "--still]\n"
     "  INPUT: a log, a track.csv, a session, or `demo`. The 2-D views need no display; track3d\n"
     "  and the benchmark need an X server (xvfb-run -a -s \"-screen 0 1280x1024x24\").",
     run_render}};

}  // namespace
}  // namespace divenav::cli
#endif
