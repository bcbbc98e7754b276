#include "plan/kick_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "math/rotation.hpp"

namespace divenav {
namespace {

constexpr double kFirstLegWindow_s = 30.0;  // the first leg's heading: its first 30 s of kicking

// The circular mean heading of the first kicking stretch.
double first_leg_heading_deg(const Track& track) {
  double east = 0.0, north = 0.0, start = -1.0;
  for (std::size_t i = 0; i < track.size(); ++i) {
    if (track.mode[i] != MotionMode::kick) continue;
    if (start < 0.0) start = track.t_s[i];
    if (track.t_s[i] - start > kFirstLegWindow_s) break;
    east += std::sin(deg_to_rad(track.heading_deg[i]));
    north += std::cos(deg_to_rad(track.heading_deg[i]));
  }
  if (start < 0.0) throw std::invalid_argument("the log has no kicking to calibrate from");
  return rad_to_deg(std::atan2(east, north));
}

}  // namespace

std::vector<double> leg_kick_counts(const Track& track, double stride_m) {
  const double out_deg = first_leg_heading_deg(track);
  std::vector<double> water_m;
  int direction = 0;  // +1 out, -1 back, 0 before the first leg
  for (std::size_t i = 1; i < track.size(); ++i) {
    if (track.mode[i] != MotionMode::kick) continue;
    const int d = std::cos(deg_to_rad(track.heading_deg[i] - out_deg)) >= 0.0 ? 1 : -1;
    if (d != direction) {
      water_m.push_back(0.0);
      direction = d;
    }
    water_m.back() += track.speed_mps[i] * (track.t_s[i] - track.t_s[i - 1]);
  }
  std::vector<double> kicks;
  for (const double w : water_m) kicks.push_back(w / stride_m);
  if (kicks.empty()) return kicks;
  std::vector<double> sorted = kicks;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::erase_if(kicks, [&](double k) { return k < 0.2 * median; });
  return kicks;
}

DiverProfile calibrate_kicks_from_track(const Track& track, double stride_m, double line_m) {
  const std::vector<double> kicks = leg_kick_counts(track, stride_m);
  if (kicks.size() < 2)
    throw std::invalid_argument("found " + std::to_string(kicks.size()) +
                                " leg(s); an out-and-back swim has at least two");
  return stride_from_kick_counts(line_m, kicks);
}

}  // namespace divenav
