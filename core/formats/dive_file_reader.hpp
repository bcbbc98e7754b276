#pragma once
// One entry point for every input (docs/formats.md): the format is found from the content, not
// the extension — a FIT header, a Suunto JSON object, a Subsurface or UDDF root element, a
// Seacraft or native/x-io CSV header, a folder or zip of phone-logger CSVs. A file that is none
// of these gets one InputError quoting its first bytes (escaped).
#include <filesystem>
#include <optional>
#include <string>

#include "formats/dive_file.hpp"

namespace divenav {

[[nodiscard]] DiveFile read_dive_file(const std::filesystem::path& path);

// The format read_dive_file reads `path` as ("fit", "suunto-json", "subsurface-xml", "uddf",
// "seacraft-csv", "sensor-logger", "phyphox", "divenav-csv": DiveFile::format), from the first
// 4 KiB or the bundle's member names only; nullopt when it is none of them (a text file, a folder
// or zip that is no recording). Throws InputError for an unreadable file or zip.
[[nodiscard]] std::optional<std::string> dive_format_of(const std::filesystem::path& path);

// The IMU log of an input, for `divenav process` and `convert`: the native CSV as it is, a
// phone recording converted. `dive_number` (1-based) must be 1 for single-recording inputs.
// Dive-computer files hold no IMU rows and are refused with a message saying what they hold.
[[nodiscard]] SensorLog load_sensor_log(const std::filesystem::path& path,
                                        std::size_t dive_number = 1);

// The same on a file already read (e.g. one whose route was looked at first).
[[nodiscard]] SensorLog sensor_log_of(DiveFile file, std::size_t dive_number = 1);

}  // namespace divenav
