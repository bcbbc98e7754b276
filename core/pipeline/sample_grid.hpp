#pragma once
// The processing grid: the one indexing of rows every stage after reading shares. A grid row is
// a log row where the IMU sampled (accelerometer and gyroscope both); the track has one row per
// grid row. The grid's rows are held as a SensorLog (`samples`) so that the orientation, mode
// and foot methods run on it unchanged, with:
//  - the device calibration applied to accelerometer, gyroscope and magnetometer (the input log
//    is never modified and never copied whole: this is the pipeline's only copy of its samples);
//  - the magnetometer's latest sample since the previous grid row (NaN when none arrived: a
//    slower magnetometer's reading is used once, at the first IMU row at or after it);
//  - pressure, depth and temperature interpolated linearly in time (NaN outside their span and
//    across gaps longer than 5 s);
//  - the log's metadata and source; not its fixes (pipeline/site.hpp takes those).
#include <Eigen/Core>
#include <vector>

#include "calib/device_calibration.hpp"
#include "io/sensor_log.hpp"

namespace divenav {

struct SampleGrid {
  SensorLog samples;  // one row per grid row, as described above

  [[nodiscard]] std::size_t size() const { return samples.size(); }
};

// Throws InputError when fewer than two rows carry both accelerometer and gyroscope samples.
// `calibration` is applied when it estimated anything.
[[nodiscard]] SampleGrid make_sample_grid(const SensorLog& log,
                                          const DeviceCalibration& calibration);

// Linear interpolation of `values` (NaN = no sample) at every time of `t_s`; NaN outside the
// sampled span and across gaps longer than `max_gap_s`.
[[nodiscard]] std::vector<double> interpolate_samples(const std::vector<double>& t_s,
                                                      const std::vector<double>& values,
                                                      double max_gap_s);

}  // namespace divenav
