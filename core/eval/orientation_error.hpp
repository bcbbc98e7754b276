#pragma once
// The BROAD benchmark's orientation error metrics (Laidig et al., Data 6(7) 2021, §3; the same
// definitions as ../shared/data/README.md): the error quaternion in the earth frame
// q_err = q_est ⊗ q_truth⁻¹, its total angle 2·acos(|w|), its heading part (rotation about the
// vertical) 2·atan(|z/w|) and its inclination part 2·acos(sqrt(w²+z²)). RMSE over the scored
// ("moving") samples, in degrees. The heading part and the inclination part are the exact
// decomposition of q_err into a rotation about up and a rotation about a horizontal axis.
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "eval/orientation_truth.hpp"

namespace divenav {

struct OrientationErrorDeg {
  double total_deg = 0.0;
  double heading_deg = 0.0;
  double inclination_deg = 0.0;
};

// Error of one estimate against one reference, both device -> ENU.
[[nodiscard]] OrientationErrorDeg orientation_error(const Eigen::Quaterniond& estimate,
                                                    const Eigen::Quaterniond& truth);

struct OrientationRmse {
  double total_deg = 0.0;
  double heading_deg = 0.0;
  double inclination_deg = 0.0;
  std::size_t samples = 0;  // scored samples (moving and with a reference)
};

// RMSE over the rows with `truth.moving` set. `estimate` is row-aligned with the truth (same
// length: the log and its truth file share their rows). A constant `truth_lag_rows` (an integer,
// may be negative) compares estimate row i with truth row i - lag; 0 is the benchmark's metric.
// Throws std::invalid_argument when the lengths differ.
[[nodiscard]] OrientationRmse orientation_rmse(const std::vector<Eigen::Quaterniond>& estimate,
                                               const OrientationTruth& truth,
                                               int truth_lag_rows = 0);

// The rotation about the vertical that best aligns the estimate's heading with the truth's over
// the scored rows (circular mean of the per-sample heading error, degrees, CCW about up). Used
// only to report how much of a heading error is a constant offset; BROAD's official 9-D metric
// does not remove it.
[[nodiscard]] double mean_heading_offset_deg(const std::vector<Eigen::Quaterniond>& estimate,
                                             const OrientationTruth& truth);

}  // namespace divenav
