#include "io/sensor_log.hpp"

#include <algorithm>
#include <cmath>

namespace divenav {

double SensorLog::median_interval_s() const {
  if (t_s.size() < 2) return 0.0;
  std::vector<double> intervals(t_s.size() - 1);
  for (std::size_t i = 1; i < t_s.size(); ++i) intervals[i - 1] = t_s[i] - t_s[i - 1];
  auto middle = intervals.begin() + static_cast<std::ptrdiff_t>(intervals.size() / 2);
  std::nth_element(intervals.begin(), middle, intervals.end());
  return *middle;
}

SampleTiming SensorLog::sample_timing() const {
  return meta("sample_timing").value_or("") == "instantaneous" ? SampleTiming::instantaneous
                                                               : SampleTiming::interval_mean;
}

std::optional<std::string> SensorLog::meta(const std::string& key) const {
  const auto found = metadata.find(key);
  if (found == metadata.end()) return std::nullopt;
  return found->second;
}

bool is_missing(double value) { return std::isnan(value); }
bool is_missing(const Eigen::Vector3d& value) { return value.hasNaN(); }

}  // namespace divenav
