#pragma once
// Named-column CSV members of a FileBundle, streamed row by row. Phone apps write comma-,
// tab- or semicolon-separated files (phyphox's "decimal comma" export uses ';' and ','), with
// quoted headers; cells of the selected columns must be numbers, and empty or NaN cells read
// as NaN (phyphox writes them when a sensor skipped a beat).
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "formats/file_bundle.hpp"

namespace divenav {

// Lower-case, unit in parentheses removed, blanks trimmed: "ACCELEROMETER Z (m/s²)" ->
// "accelerometer z".
[[nodiscard]] std::string header_key(std::string_view header);

// `select` gets the raw headers and returns, per wanted quantity, a column index (or -1 for an
// optional one that is absent; it may throw for a required one). `row` then gets one value per
// selected index (NaN for -1) with the row's line number. Stops early when `row` returns false.
void read_bundle_csv(
    const FileBundle& bundle, const std::string& member,
    const std::function<std::vector<int>(const std::vector<std::string>& headers)>& select,
    const std::function<bool(const std::vector<double>& values, std::size_t line)>& row);

}  // namespace divenav
