#pragma once
// What `divenav inspect` shows of an input: its format and, per dive, the start (UTC), duration,
// max depth, fixes in degrees, events, the device's route, and for IMU inputs the sensors and
// their rates. The same JSON feeds the docs' formats table (scripts/formats_table.sh).
#include <nlohmann/json.hpp>
#include <string>

#include "formats/dive_file.hpp"

namespace divenav {

[[nodiscard]] nlohmann::json inspect_dive_file(const DiveFile& file);

// The same as readable lines, one block per dive.
[[nodiscard]] std::string format_inspection(const nlohmann::json& inspection);

}  // namespace divenav
