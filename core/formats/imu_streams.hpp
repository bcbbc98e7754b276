#pragma once
// Phone loggers write each sensor to its own file at its own rate. These streams are put on one
// row grid, the accelerometer's: the gyroscope, gravity and magnetometer are interpolated
// linearly at the accelerometer's times (NaN outside their span), pressure is placed on the
// nearest row (the native log's multi-rate convention: NaN elsewhere).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "io/sensor_log.hpp"

namespace divenav {

struct VectorStream {
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> value;
  [[nodiscard]] bool empty() const { return t_s.empty(); }
  [[nodiscard]] double rate_hz() const;  // from the median interval; 0 with fewer than 2 samples
};

struct ScalarStream {
  std::vector<double> t_s;
  std::vector<double> value;
  [[nodiscard]] bool empty() const { return t_s.empty(); }
};

// Linear interpolation at `t_s`; NaN outside the stream's span or across a gap longer than
// `max_gap_s`.
[[nodiscard]] Eigen::Vector3d interpolate(const VectorStream& stream, double t_s, double max_gap_s,
                                          std::size_t& cursor);

struct ImuStreams {
  VectorStream specific_force_mps2;  // already in DiveNav's convention (+g up at rest)
  VectorStream gyro_radps;
  VectorStream mag_uT;        // may be empty
  ScalarStream pressure_hpa;  // may be empty
  std::vector<SurfaceFix> fixes;
};

// Rows at the accelerometer's times, t_s kept as given (the caller makes it start near 0).
[[nodiscard]] SensorLog assemble_sensor_log(const ImuStreams& streams, const std::string& source);

}  // namespace divenav
