#pragma once
// Seacraft ENC scooter console export (docs/formats.md, "Seacraft ENC CSV"): Date (d.M.yyyy),
// Time (H:mm:ss, wall clock), Pos3Dx/Pos3Dy/Pos3Dz (north, east, depth down, metres from the
// first row), Course (magnetic degrees), Speed (m/min), Distance, Temp, BattV (below 0 = status
// codes, not read). Columns are found by name. When the console gets a GPS fix at the surface
// its position jumps to the re-fixed frame: that step is a re-fix, not a swim, so it is taken out
// of the route (which stays continuous) and kept as a "gps-refix" event holding the correction.
#include <string>
#include <string_view>

#include "formats/dive_file.hpp"

namespace divenav {

struct SeacraftSettings {
  // A step between two rows is a re-fix when it is longer than this and faster than the speed
  // below, and the scooter is at the surface. A scooter does at most ~1.5 m/s.
  double refix_min_step_m = 20.0;
  double refix_min_speed_mps = 3.0;
  double surface_depth_m = 1.0;
};

[[nodiscard]] bool looks_like_seacraft_csv(std::string_view head);
[[nodiscard]] DiveFile parse_seacraft_csv(std::string_view text, const std::string& source,
                                          const SeacraftSettings& settings = {});

}  // namespace divenav
