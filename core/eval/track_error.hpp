#pragma once
// How far a reconstructed track is from the truth, and whether its error ellipses are honest.
// Positions are compared in the truth's ENU frame: when both tracks carry a geographic origin the
// estimate is moved through latitude/longitude (GeographicLib), so an entry fix's own error counts.
#include <optional>

#include "sim/truth_io.hpp"
#include "track/track.hpp"

namespace divenav {

struct TrackError {
  std::size_t rows = 0;
  double truth_distance_m = 0.0;  // horizontal path length of the truth
  double rms_horizontal_m = 0.0;  // over all compared rows
  double final_horizontal_m = 0.0;
  double max_horizontal_m = 0.0;
  double rms_percent_of_distance = 0.0;
  double final_percent_of_distance = 0.0;
  double coverage_95 = 0.0;  // fraction of rows whose truth lies inside the 95% ellipse
  // Median over rows of the squared Mahalanobis distance of the truth from the estimate: χ²(2)
  // when the ellipses are honest, median 1.39; far below, the ellipses are wider than the
  // errors (coverage alone saturates at 1 and cannot say by how much).
  double median_mahalanobis_sq = 0.0;
  double heading_rms_deg = 0.0;
  double depth_rms_m = 0.0;
};

// Rows are matched by time (nearest truth row); rows before `from_s` are skipped.
[[nodiscard]] TrackError compare_tracks(const Track& estimate, const Track& truth,
                                        double from_s = 0.0);

}  // namespace divenav
