#include "scene/track_colouring.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "models/text_format.hpp"

namespace divenav::ui {

std::string colouring_title(TrackColouring colouring) {
  switch (colouring) {
    case TrackColouring::mode:
      return "Motion mode";
    case TrackColouring::time:
      return "Time since start (min)";
    case TrackColouring::speed:
      return "Speed (m/s)";
    case TrackColouring::uncertainty:
      return "95% position\nuncertainty (m)";
  }
  return {};
}

std::string colouring_name(TrackColouring colouring) {
  switch (colouring) {
    case TrackColouring::mode:
      return "mode";
    case TrackColouring::time:
      return "time";
    case TrackColouring::speed:
      return "speed";
    case TrackColouring::uncertainty:
      return "uncertainty";
  }
  return {};
}

std::optional<TrackColouring> colouring_from_name(const std::string& name) {
  for (const TrackColouring colouring : kAllColourings) {
    if (colouring_name(colouring) == name) return colouring;
  }
  return std::nullopt;
}

std::vector<double> colour_values(const Track& track, TrackColouring colouring) {
  std::vector<double> values(track.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < track.size(); ++i) {
    switch (colouring) {
      case TrackColouring::mode:
        values[i] = static_cast<double>(track.mode[i]);
        break;
      case TrackColouring::time:
        values[i] = (track.t_s[i] - track.t_s.front()) / 60.0;
        break;
      case TrackColouring::speed:
        values[i] = track.speed_mps[i];
        break;
      case TrackColouring::uncertainty:
        values[i] = ellipse_95(track.cov_en_m2[i]).semi_major_m;
        break;
    }
  }
  return values;
}

ColourRange rounded_colour_range(const std::vector<double>& values) {
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (const double v : values) {
    if (std::isfinite(v)) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  if (!std::isfinite(low)) low = high = 0.0;
  if (high - low < 1e-9) high = low + 1.0;
  const double step = nice_step((high - low) / 5.0);
  return {std::floor(low / step) * step, std::ceil(high / step) * step, step};
}

std::vector<MotionMode> modes_present(const Track& track) {
  bool present[4] = {false, false, false, false};
  for (const MotionMode mode : track.mode) present[static_cast<int>(mode)] = true;
  std::vector<MotionMode> shown;
  for (const MotionMode mode :
       {MotionMode::kick, MotionMode::glide, MotionMode::rest, MotionMode::unknown}) {
    if (present[static_cast<int>(mode)]) shown.push_back(mode);
  }
  return shown;
}

double suggested_depth_exaggeration(const Track& track) {
  if (track.size() < 2) return 1.0;
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  double depth_span_m = 0.0;
  for (std::size_t i = 0; i < track.size(); ++i) {
    low = low.cwiseMin(track.position_enu_m[i].head<2>());
    high = high.cwiseMax(track.position_enu_m[i].head<2>());
    depth_span_m = std::max(depth_span_m, -track.position_enu_m[i].z());
  }
  const double horizontal_m = (high - low).maxCoeff();
  if (!(depth_span_m > 0.1) || !(horizontal_m > 0.0)) return 1.0;
  // Aim for a depth span of about half the horizontal extent (nearest step on a log scale),
  // never squashing it.
  const double wanted = 0.5 * horizontal_m / depth_span_m;
  double chosen = 1.0;
  for (const double step : {1.0, 2.0, 3.0, 5.0, 10.0, 20.0, 30.0, 50.0}) {
    if (std::fabs(std::log(step / wanted)) < std::fabs(std::log(chosen / wanted))) chosen = step;
  }
  return chosen;
}

}  // namespace divenav::ui
