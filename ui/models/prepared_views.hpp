#pragma once
// What the views draw that takes time proportional to the dive's length, computed once per
// dive on the load job's worker thread (view_preparation.hpp) and handed to the GUI thread
// with the DiveData: the 3-D geometry and its level of detail, the depth profile's mode bands,
// the heading comparison's unwrapped curves and residuals, the raw signals. Qt-free.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "scene/track_geometry.hpp"

namespace divenav::ui {

using SharedSeries = std::shared_ptr<const std::vector<double>>;

// Depth profile: per motion mode, how many samples before index i are in it (prefix counts,
// size n + 1), so the band colour of a pixel column is a difference of two counts.
struct DepthBands {
  std::array<std::vector<unsigned>, 4> mode_counts;
  double deepest_m = 1.0;  // at least 1 m, so an empty or flat profile still has a scale
  bool has_depth = false;
  std::optional<std::array<double, 2>> temperature_c;  // coldest, warmest
};

// Heading comparison, one entry per DiveData::headings (same order).
struct HeadingCurves {
  std::vector<SharedSeries> unwrapped_deg;  // +360 per turn, shifted to start near the first
  std::vector<SharedSeries> sigma_deg;      // null when the method gives none
  std::vector<SharedSeries> residual_deg;   // minus the reference, in (-180, 180]; null for it
  int reference = -1;                       // truth, else the smoother; -1 when neither
  bool against_truth = false;
};

// Signals view: the raw accelerometer in device axes and its magnitude.
struct RawSignals {
  SharedSeries t_s;
  std::array<SharedSeries, 3> accel_mps2;
  SharedSeries magnitude_mps2;
};

// Plan view: the extent of the track and its largest ellipse, for the first fit.
struct PlanExtent {
  Eigen::Vector2d low_en_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d high_en_m = Eigen::Vector2d::Zero();
  double largest_ellipse_m = 0.0;
};

struct PreparedViews {
  std::shared_ptr<const TrackGeometry> track_3d;  // at the suggested exaggeration
  DepthBands depth;
  HeadingCurves heading;
  RawSignals sensor;
  PlanExtent plan;
};

}  // namespace divenav::ui
