#pragma once
// phyphox CSV export (docs/formats.md, "phyphox"): `Raw Data.csv` with every sensor's columns,
// or one CSV per sensor (Accelerometer.csv, Gyroscope.csv, Magnetometer.csv, Pressure.csv,
// Location.csv), each with `Time (s)` relative to the experiment's start, plus `meta/time.csv`
// holding the absolute start ("START" row, system time in Unix seconds). Headers such as
// "Acceleration x (m/s^2)"; numbers in E-notation; NaN cells occur (skipped). Comma, tab and
// semicolon/decimal-comma exports are read. Acceleration "with g" is the specific force in
// Android's convention, which phyphox uses on both platforms.
#include <string>

#include "formats/dive_file.hpp"
#include "formats/file_bundle.hpp"

namespace divenav {

[[nodiscard]] bool looks_like_phyphox(const FileBundle& bundle);
[[nodiscard]] DiveFile read_phyphox(const FileBundle& bundle, const std::string& source);

}  // namespace divenav
