#pragma once
// The 3-D track as the scene draws it, computed once per track and exaggeration (it costs
// about a second for a 2-hour dive, so the load job builds it off the GUI thread): the points
// with depth scaled, their level of detail, the scene's bounds, the simplified surface shadow,
// and the colour values of every colouring. Qt-free and VTK-free.
#include <Eigen/Core>
#include <array>
#include <atomic>
#include <memory>
#include <vector>

#include "scene/polyline_lod.hpp"
#include "scene/track_colouring.hpp"
#include "track/track.hpp"

namespace divenav::ui {

// Above this many samples the still picture is drawn simplified, to this fraction of a pixel
// (see TrackScene::set_simplify_still_picture).
inline constexpr std::size_t kSimplifyStillAbovePoints = 20000;
inline constexpr double kStillTolerance_px = 0.25;

struct TrackGeometry {
  double exaggeration = 1.0;
  std::vector<Eigen::Vector3d> points;  // ENU metres, up scaled by the exaggeration
  PolylineLod lod;                      // mode changes always kept (colour edges stay sharp)
  // x min, x max, y min, y max, z min, z max: the track with a margin, the surface included.
  std::array<double, 6> bounds{0, 0, 0, 0, 0, 0};
  double span_m = 0.0;                  // the larger horizontal side of the bounds
  std::vector<Eigen::Vector3d> shadow;  // the track on the surface, simplified to 0.2% of span
  std::array<std::vector<double>, 4> colour_values;  // per TrackColouring, one per sample
  std::array<ColourRange, 4> colour_ranges;
  std::vector<MotionMode> modes;  // present, in legend order

  [[nodiscard]] bool empty() const { return points.empty(); }
  [[nodiscard]] const std::vector<double>& values(TrackColouring c) const {
    return colour_values[static_cast<std::size_t>(c)];
  }
  [[nodiscard]] const ColourRange& range(TrackColouring c) const {
    return colour_ranges[static_cast<std::size_t>(c)];
  }
};

// Everything above for `track` drawn with depth times `exaggeration`. `colours` from an earlier
// geometry of the same track are reused (they do not depend on the exaggeration).
[[nodiscard]] std::shared_ptr<const TrackGeometry> build_track_geometry(
    const Track& track, double exaggeration, const TrackGeometry* colours = nullptr);

}  // namespace divenav::ui
