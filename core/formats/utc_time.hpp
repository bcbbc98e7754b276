#pragma once
// Calendar times as the dive-log formats write them, to and from Unix seconds (UTC). Civil-date
// arithmetic after H. Hinnant's days_from_civil, so no time-zone database or locale is involved.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace divenav {

// Days since 1970-01-01 of a proleptic Gregorian date.
[[nodiscard]] std::int64_t days_from_civil(int year, unsigned month, unsigned day);

// "YYYY-MM-DDTHH:MM:SS[.fff][Z|±HH:MM|±HHMM]" (a space may replace the T). Without a zone the
// time is taken as UTC and `had_zone` (when given) is set false. nullopt when malformed: callers
// turn that into an InputError at the right position.
[[nodiscard]] std::optional<double> parse_iso8601_utc(std::string_view text,
                                                      bool* had_zone = nullptr);

// Unix seconds -> "YYYY-MM-DDTHH:MM:SSZ" (with milliseconds when `millis`).
[[nodiscard]] std::string format_iso8601_utc(double unix_s, bool millis = false);

// Splits Unix seconds into the date and clock parts formats such as Subsurface's want.
struct CivilTime {
  int year = 1970;
  unsigned month = 1;
  unsigned day = 1;
  unsigned hour = 0;
  unsigned minute = 0;
  unsigned second = 0;
};
[[nodiscard]] CivilTime civil_from_unix(double unix_s);

}  // namespace divenav
