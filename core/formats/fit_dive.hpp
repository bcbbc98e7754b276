#pragma once
// Dives out of a FIT activity (docs/formats.md, "FIT"): `record` (20) depth field 92 (mm),
// temperature 13 (°C), positions 0/1; `session` (18) start time 2, elapsed time 7 (ms), entry
// position 3/4 and exit position 38/39 (sint32 semicircles; either may be absent);
// `dive_summary` (268) max depth 3 and bottom time 11 for the session; `event` (21); `file_id`
// (0) manufacturer. One dive per session; records are assigned to the session whose time span
// holds them.
#include <string>
#include <string_view>

#include "formats/dive_file.hpp"
#include "formats/fit_decoder.hpp"

namespace divenav {

// degrees = semicircles × 180 / 2³¹
[[nodiscard]] double semicircles_to_degrees(double semicircles);

[[nodiscard]] DiveFile parse_fit_dives(std::string_view bytes, const std::string& source);

}  // namespace divenav
