#pragma once
// The device's yaw in its housing against the diver's swim direction (issue 15, "the device
// strapped askew"), from the motion itself: a fin kick pushes the body along the way it swims,
// so while kicking the horizontal acceleration oscillates along the direction of travel (surge);
// heave is vertical and drops out of the horizontal plane. (The attitude used is the filter's with
// its kick-band part replaced by the gyroscope's, see the .cpp.) The principal axis of the
// horizontal acceleration, high-passed to the kick band and seen from the device's own heading, is
// the swim direction relative to the device's +x: travel heading = device heading + yaw offset.
//
// Its σ comes from the data: the dive's kicking is cut into chunks, each gives its own axis, and
// the spread of the chunks over √(chunks) is the statistical part; a floor stands for what the
// data cannot show (a kick whose thrust is not exactly along the track: sideslip, an uneven kick).
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "math/sample_timing.hpp"

namespace divenav {

struct MountingSettings {
  double high_pass_window_s = 2.0;  // centred moving mean removed: below the kick band
  double attitude_window_s = 4.0;   // the attitude filter's correction averaged over this
  SampleTiming timing = SampleTiming::interval_mean;  // of the gyroscope's readings
  double chunk_s = 60.0;                              // kicking time per chunk of the σ
  std::size_t min_chunks = 3;                         // fewer: no estimate
  // Major over minor axis of the scatter at least this: the kicks have a clear thrust axis.
  double min_axis_ratio = 2.0;
  double floor_sigma_deg = 1.5;  // thrust axis against the track, beyond the data's own spread
};

struct MountingEstimate {
  // Clockwise (as a heading) from the device's +x heading to the direction of travel.
  double yaw_offset_deg = 0.0;
  double sigma_deg = 0.0;
  std::size_t chunks = 0;
  double axis_ratio = 0.0;  // √(major/minor eigenvalue) of the whole dive's scatter
};

// `kicking[i]`: row i lies within a kick cycle. Returns nullopt (with `why` set when given) when
// there are too few kicking chunks or no clear thrust axis.
[[nodiscard]] std::optional<MountingEstimate> estimate_mounting(
    const std::vector<double>& t_s, const std::vector<Eigen::Quaterniond>& device_to_enu,
    const std::vector<Eigen::Vector3d>& accel_mps2, const std::vector<Eigen::Vector3d>& gyro_radps,
    const std::vector<bool>& kicking, const MountingSettings& settings, std::string* why = nullptr);

}  // namespace divenav
