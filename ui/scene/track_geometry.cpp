#include "scene/track_geometry.hpp"

#include <algorithm>

namespace divenav::ui {

namespace {

std::array<double, 6> bounds_of(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d low = points.front();
  Eigen::Vector3d high = low;
  for (const Eigen::Vector3d& p : points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  high.z() = std::max(high.z(), 0.0);  // the surface is always in view
  // A margin, and never a flat box (a track along one axis still gets a readable grid).
  const double span = std::max((high - low).head<2>().maxCoeff(), 1.0);
  low.head<2>() -= Eigen::Vector2d::Constant(0.05 * span);
  high.head<2>() += Eigen::Vector2d::Constant(0.05 * span);
  if (high.z() - low.z() < 0.02 * span) low.z() = high.z() - 0.02 * span;
  return {low.x(), high.x(), low.y(), high.y(), low.z(), high.z()};
}

void fill_colours(const Track& track, TrackGeometry& g) {
  for (const TrackColouring colouring : kAllColourings) {
    const auto k = static_cast<std::size_t>(colouring);
    g.colour_values[k] = colour_values(track, colouring);
    g.colour_ranges[k] = rounded_colour_range(g.colour_values[k]);
  }
  g.modes = modes_present(track);
}

}  // namespace

std::shared_ptr<const TrackGeometry> build_track_geometry(const Track& track, double exaggeration,
                                                          const TrackGeometry* colours) {
  auto g = std::make_shared<TrackGeometry>();
  g->exaggeration = exaggeration;
  if (track.size() == 0) return g;
  g->points.reserve(track.size());
  std::vector<std::size_t> mode_changes;
  for (std::size_t i = 0; i < track.size(); ++i) {
    Eigen::Vector3d p = track.position_enu_m[i];
    p.z() *= exaggeration;
    g->points.push_back(p);
    if (i > 0 && track.mode[i] != track.mode[i - 1]) {
      mode_changes.push_back(i - 1);
      mode_changes.push_back(i);
    }
  }
  g->lod = PolylineLod(g->points, mode_changes);
  g->bounds = bounds_of(g->points);
  g->span_m = std::max(g->bounds[1] - g->bounds[0], g->bounds[3] - g->bounds[2]);
  for (const std::size_t index : g->lod.select(0.002 * g->span_m)) {
    g->shadow.emplace_back(g->points[index].x(), g->points[index].y(), 0.0);
  }
  if (colours && colours->points.size() == track.size()) {
    g->colour_values = colours->colour_values;
    g->colour_ranges = colours->colour_ranges;
    g->modes = colours->modes;
  } else {
    fill_colours(track, *g);
  }
  return g;
}

}  // namespace divenav::ui
