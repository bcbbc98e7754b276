#include "formats/imu_streams.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/input_error.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxGapS = 1.0;  // longer gaps are not bridged by interpolation

}  // namespace

double VectorStream::rate_hz() const {
  if (t_s.size() < 2) return 0.0;
  std::vector<double> intervals;
  intervals.reserve(t_s.size() - 1);
  for (std::size_t i = 1; i < t_s.size(); ++i) intervals.push_back(t_s[i] - t_s[i - 1]);
  std::nth_element(intervals.begin(),
                   intervals.begin() + static_cast<std::ptrdiff_t>(intervals.size() / 2),
                   intervals.end());
  const double median = intervals[intervals.size() / 2];
  return median > 0.0 ? 1.0 / median : 0.0;
}

Eigen::Vector3d interpolate(const VectorStream& stream, double t_s, double max_gap_s,
                            std::size_t& cursor) {
  const Eigen::Vector3d none = Eigen::Vector3d::Constant(kNaN);
  if (stream.t_s.empty() || t_s < stream.t_s.front() || t_s > stream.t_s.back()) return none;
  while (cursor + 1 < stream.t_s.size() && stream.t_s[cursor + 1] < t_s) ++cursor;
  if (cursor + 1 >= stream.t_s.size()) return stream.value.back();
  const double t0 = stream.t_s[cursor];
  const double t1 = stream.t_s[cursor + 1];
  if (t1 - t0 > max_gap_s) return none;
  const double w = t1 > t0 ? (t_s - t0) / (t1 - t0) : 0.0;
  return (1.0 - w) * stream.value[cursor] + w * stream.value[cursor + 1];
}

SensorLog assemble_sensor_log(const ImuStreams& streams, const std::string& source) {
  if (streams.specific_force_mps2.empty())
    throw InputError(source, 0, 0, "no accelerometer samples");
  if (streams.gyro_radps.empty())
    throw InputError(source, 0, 0, "no gyroscope samples: DiveNav needs the rotation rate");
  SensorLog log;
  log.source = source;
  log.fixes = streams.fixes;
  const std::size_t rows = streams.specific_force_mps2.t_s.size();
  log.t_s.reserve(rows);
  std::size_t gyro_cursor = 0;
  std::size_t mag_cursor = 0;
  const bool has_mag = !streams.mag_uT.empty();
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = streams.specific_force_mps2.t_s[i];
    const Eigen::Vector3d gyro = interpolate(streams.gyro_radps, t, kMaxGapS, gyro_cursor);
    if (gyro.hasNaN()) continue;  // before the gyroscope started or across a gap
    log.t_s.push_back(t);
    log.accel_mps2.push_back(streams.specific_force_mps2.value[i]);
    log.gyro_radps.push_back(gyro);
    if (has_mag) log.mag_uT.push_back(interpolate(streams.mag_uT, t, kMaxGapS, mag_cursor));
  }
  if (log.t_s.empty())
    throw InputError(source, 0, 0, "the accelerometer and gyroscope never overlap in time");
  if (!streams.pressure_hpa.empty()) {
    log.pressure_hpa.assign(log.t_s.size(), kNaN);
    for (std::size_t k = 0; k < streams.pressure_hpa.t_s.size(); ++k) {
      const double t = streams.pressure_hpa.t_s[k];
      const auto it = std::lower_bound(log.t_s.begin(), log.t_s.end(), t);
      std::size_t row = static_cast<std::size_t>(it - log.t_s.begin());
      if (row == log.t_s.size() || (row > 0 && t - log.t_s[row - 1] < log.t_s[row] - t)) --row;
      if (std::abs(log.t_s[row] - t) <= kMaxGapS)
        log.pressure_hpa[row] = streams.pressure_hpa.value[k];
    }
  }
  return log;
}

}  // namespace divenav
