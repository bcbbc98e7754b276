#pragma once
// UDDF 3.x (docs/formats.md, "UDDF"): profiledata/repetitiongroup/dive/samples/waypoint with
// divetime (s), depth (m), temperature (K); sites in divesite/site/geography, linked from the
// dive by <link ref>. Real exports hold several dives (and empty placeholder dives, skipped),
// sites at 0.0/0.0 meaning "no position", and malformed time-zone offsets (read as wall clock,
// with a warning).
#include <string>
#include <string_view>

#include "formats/dive_file.hpp"

namespace divenav {

[[nodiscard]] bool looks_like_uddf(std::string_view head);
[[nodiscard]] DiveFile parse_uddf(std::string_view text, const std::string& source);

}  // namespace divenav
