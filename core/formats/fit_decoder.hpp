#pragma once
// A small decoder of the FIT container (Garmin's Flexible and Interoperable Data Transfer,
// docs/formats.md "FIT"): file header and CRC, definition and data messages, both byte orders
// (per definition), compressed-timestamp headers, developer fields (skipped by size, counted),
// chained files. No C/C++ FIT library is packaged in Debian. Only what a dive log needs is
// interpreted here (numbers and strings per field); the meaning of message and field numbers
// lives in fit_dive.*.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace divenav {

struct FitValue {
  std::uint8_t field = 0;
  double number = 0.0;  // the first element, NaN for the type's "invalid" value or a string
  std::string text;     // string fields only
};

struct FitMessage {
  std::uint16_t global = 0;                // global message number (20 = record, 18 = session, ...)
  std::optional<std::uint32_t> timestamp;  // field 253 or from a compressed header (FIT epoch s)
  std::vector<FitValue> values;
  std::size_t developer_fields = 0;  // present but not interpreted
  std::size_t offset = 0;            // byte offset of the record header, for messages

  [[nodiscard]] const FitValue* find(std::uint8_t field) const;
  // NaN when the field is absent or invalid.
  [[nodiscard]] double number(std::uint8_t field) const;
};

struct FitSummary {
  std::size_t messages = 0;
  std::size_t definitions = 0;
  std::size_t compressed_timestamps = 0;
  std::size_t developer_fields = 0;
  std::size_t chained_files = 0;
};

// True when the bytes carry the ".FIT" signature of a FIT header.
[[nodiscard]] bool looks_like_fit(std::string_view head);

// Calls `handle` for every data message in order. Throws InputError("byte offset N: ...") for a
// bad header, a CRC mismatch, an undefined local message or a file cut short.
FitSummary decode_fit(std::string_view bytes, const std::string& source,
                      const std::function<void(const FitMessage&)>& handle);

// The FIT CRC-16 (as in the FIT SDK), over `bytes` starting from `crc`.
[[nodiscard]] std::uint16_t fit_crc(std::string_view bytes, std::uint16_t crc = 0);

// Seconds between the Unix epoch and FIT's (1989-12-31T00:00:00Z).
inline constexpr double kFitEpochUnixS = 631065600.0;

}  // namespace divenav
