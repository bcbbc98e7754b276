#pragma once
// Where the device lies still: the first rest segment of a log gives the gyro bias, the noise
// figures, the initial attitude and the reference magnetic field (field strength and dip) that
// later samples are checked against. Also a per-row stillness flag for zero-rate updates.
#include <cstddef>
#include <optional>
#include <vector>

#include "io/sensor_log.hpp"

namespace divenav {

struct RestDetectionSettings {
  double window_s = 0.5;                // length of the windows the test runs on
  double min_duration_s = 1.0;          // shortest run of still windows that counts as rest
  double gyro_std_radps = 0.02;         // per-axis standard deviation of the rate in a window
  double gyro_mean_radps = 0.1;         // |mean rate| bound: a bias larger than this is motion
  double accel_norm_std_mps2 = 0.15;    // standard deviation of |a| in a window
  double accel_norm_offset_mps2 = 0.6;  // | mean |a| - standard g | bound (tolerates scale errors)
};

struct RestRows {
  std::size_t begin = 0;  // first row
  std::size_t end = 0;    // one past the last row
  [[nodiscard]] std::size_t rows() const { return end - begin; }
};

// Per-row flag: the row lies in a window that passes the stillness test (1) or not (0).
[[nodiscard]] std::vector<unsigned char> still_rows(const SensorLog& log,
                                                    const RestDetectionSettings& settings = {});

// The first run of still rows lasting at least `min_duration_s`; nullopt when there is none.
[[nodiscard]] std::optional<RestRows> first_rest_segment(
    const SensorLog& log, const RestDetectionSettings& settings = {});
// The same from flags already computed by still_rows.
[[nodiscard]] std::optional<RestRows> first_rest_segment(const std::vector<double>& t_s,
                                                            const std::vector<unsigned char>& still,
                                                            double min_duration_s);

}  // namespace divenav
