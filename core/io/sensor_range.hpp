#pragma once
// What each sensor channel can physically read, in our units (m/s², rad/s, µT, hPa, m, °C). A
// value outside is a corrupt row or a wrong unit, never a measurement (issue 14: nine rows of
// 1e308 m/s² were once accepted and gave "0 m swum"). The bounds are wide on purpose: the widest
// ranges of MEMS parts and the extremes of the Earth, so that no real log is refused.
#include <string>

#include "io/log_columns.hpp"

namespace divenav {

struct SensorRange {
  double min = 0.0;
  double max = 0.0;
  const char* unit = "";
  const char* reason = "";  // where the bound comes from, for the error message
};

// The range of one axis (or the scalar) of a channel; time has no range (min > max).
[[nodiscard]] SensorRange physical_range(Channel channel);

// "" when `value` is inside the channel's range, otherwise why it cannot be a reading.
[[nodiscard]] std::string out_of_range_reason(Channel channel, double value);

}  // namespace divenav
