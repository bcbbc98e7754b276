#pragma once
// Sensor Logger (phone app; docs/formats.md, "Sensor Logger"): a folder or zip of CSVs,
// `Accelerometer.csv`, `Gyroscope.csv`, `Magnetometer.csv`, `Gravity.csv`, `Barometer.csv`
// (pressure hPa), `Location.csv`, `Metadata.csv` (platform, appVersion, sampleRateMs,
// standardisation). Each sensor file has `time` (Unix ns), `seconds_elapsed` and the axes,
// found by name, never by position. The calibrated accelerometer excludes gravity, which is in
// Gravity.csv; the specific force is rebuilt as accelerometer + gravity. iOS recordings without
// the standardisation flag use Apple's sign convention (gravity reads about -9.8 on z lying face
// up), so their sum is negated into DiveNav's (+g up at rest, Android's); with the flag they are
// already in Android's.
#include <filesystem>
#include <string>

#include "formats/dive_file.hpp"
#include "formats/file_bundle.hpp"

namespace divenav {

[[nodiscard]] bool looks_like_sensor_logger(const FileBundle& bundle);
[[nodiscard]] DiveFile read_sensor_logger(const FileBundle& bundle, const std::string& source);

}  // namespace divenav
