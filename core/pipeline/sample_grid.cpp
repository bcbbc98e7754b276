#include "pipeline/sample_grid.hpp"

#include <cmath>
#include <limits>

#include "io/input_error.hpp"

namespace divenav {

std::vector<double> interpolate_samples(const std::vector<double>& t_s,
                                        const std::vector<double>& values, double max_gap_s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> out(t_s.size(), nan);
  std::size_t previous = t_s.size();  // index of the last sample seen
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (std::isnan(values[i])) continue;
    out[i] = values[i];
    if (previous < i && t_s[i] - t_s[previous] <= max_gap_s) {
      const double span = t_s[i] - t_s[previous];
      for (std::size_t j = previous + 1; j < i; ++j) {
        const double w = span > 0.0 ? (t_s[j] - t_s[previous]) / span : 0.0;
        out[j] = (1.0 - w) * values[previous] + w * values[i];
      }
    }
    previous = i;
  }
  return out;
}

namespace {

std::vector<double> pick(const std::vector<double>& column, const std::vector<std::size_t>& rows) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const std::size_t row : rows) out.push_back(column[row]);
  return out;
}

// The latest magnetometer sample in the log rows since the previous grid row (NaN when none):
// each sample is used once, so a filter never fuses one reading twice.
std::vector<Eigen::Vector3d> latest_mag(const SensorLog& log,
                                        const std::vector<std::size_t>& rows) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(rows.size());
  const Eigen::Vector3d none = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::size_t next_row = 0;
  for (const std::size_t row : rows) {
    Eigen::Vector3d latest = none;
    for (; next_row <= row; ++next_row) {
      if (!log.mag_uT[next_row].hasNaN()) latest = log.mag_uT[next_row];
    }
    out.push_back(latest);
  }
  return out;
}

}  // namespace

SampleGrid make_sample_grid(const SensorLog& log, const DeviceCalibration& calibration) {
  SampleGrid grid;
  SensorLog& rows = grid.samples;
  rows.source = log.source;
  rows.metadata = log.metadata;
  std::vector<std::size_t> log_row;  // the log row of each grid row
  log_row.reserve(log.size());
  rows.t_s.reserve(log.size());
  rows.accel_mps2.reserve(log.size());
  rows.gyro_radps.reserve(log.size());
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (log.accel_mps2[i].hasNaN() || log.gyro_radps[i].hasNaN()) continue;
    log_row.push_back(i);
    rows.t_s.push_back(log.t_s[i]);
    rows.accel_mps2.push_back(log.accel_mps2[i]);
    rows.gyro_radps.push_back(log.gyro_radps[i]);
  }
  if (rows.size() < 2) {
    throw InputError(log.source, 0, 0,
                     "fewer than two rows with both accelerometer and gyroscope samples");
  }
  if (log.has_mag()) rows.mag_uT = latest_mag(log, log_row);
  constexpr double kMaxInterpolationGap_s = 5.0;
  const auto onto_grid = [&](const std::vector<double>& column) {
    return pick(interpolate_samples(log.t_s, column, kMaxInterpolationGap_s), log_row);
  };
  if (log.has_pressure()) rows.pressure_hpa = onto_grid(log.pressure_hpa);
  if (log.has_depth()) rows.depth_m = onto_grid(log.depth_m);
  if (log.has_temperature()) rows.temp_c = onto_grid(log.temp_c);
  if (calibration.estimated.any()) apply_calibration(rows, calibration);
  return grid;
}

}  // namespace divenav
