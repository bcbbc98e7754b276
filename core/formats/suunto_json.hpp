#pragma once
// Suunto app JSON export (docs/formats.md, "Suunto app JSON"): `DeviceLog.Samples[]` is one
// mixed stream of records stamped `TimeISO8601` (local time with its UTC offset). Read: Depth
// (m), Temperature (K -> °C), DiveRoute {X east, Y north, Z up} (m), DiveRouteOrigin (degrees,
// 0/0 = no fix), GPS samples Latitude/Longitude (radians!), DiveEvents and Events.
#include <string>
#include <string_view>

#include "formats/dive_file.hpp"

namespace divenav {

// True when the text is a JSON object with a "DeviceLog" holding "Samples".
[[nodiscard]] bool looks_like_suunto_json(std::string_view head);

// Throws InputError with file:line:col for malformed JSON or a bad sample.
[[nodiscard]] DiveFile parse_suunto_json(std::string_view text, const std::string& source);

}  // namespace divenav
