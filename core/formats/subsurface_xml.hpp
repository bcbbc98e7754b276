#pragma once
// Subsurface's own XML (`.xml`, `.ssrf`; docs/formats.md, "Subsurface XML"): version 3 puts
// sites in <divesites><site uuid gps='LAT LON'> referenced by the dive's divesiteid; version 2
// has <location gps=…> in the dive. Samples repeat temp and bearing only when they change, so
// both are carried forward (bearing -1 = none); heading events (type 23) and GPS1/GPS2
// extradata (entry/exit) are kept; a dive may hold several <divecomputer> elements (the first
// gives the profile, the others are named) and a file several dives, also inside <trip>.
#include <string>
#include <string_view>

#include "formats/dive_file.hpp"

namespace divenav {

[[nodiscard]] bool looks_like_subsurface_xml(std::string_view head);
[[nodiscard]] DiveFile parse_subsurface_xml(std::string_view text, const std::string& source);

// "31:00 min", "1:02:03 min", "45 min", "12 s" -> seconds; nullopt when malformed.
[[nodiscard]] std::optional<double> parse_subsurface_duration(std::string_view text);

}  // namespace divenav
