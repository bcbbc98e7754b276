#pragma once
// Kick calibration from a recorded out-and-back swim over a line of known length: the
// reconstructed track's kicking rows are split into legs by swim direction (out / back, against
// the first leg's mean heading), and each leg's kick count is the pipeline's kick-driven distance
// through the water divided by the stride it used (the kick speed model conserves
// stride × kicks, position/kick_speed_model.hpp). Each leg then gives line / kicks metres per
// kick (diver_profile.hpp).
#include <vector>

#include "pipeline/process.hpp"
#include "plan/diver_profile.hpp"

namespace divenav {

// Kick counts of the legs of `track` (legs shorter than a fifth of the median are turn
// fragments and dropped). `stride_m` is the stride the reconstruction used.
[[nodiscard]] std::vector<double> leg_kick_counts(const Track& track, double stride_m);

// Throws std::invalid_argument when fewer than two legs are found.
[[nodiscard]] DiverProfile calibrate_kicks_from_track(const Track& track, double stride_m,
                                                      double line_m);

}  // namespace divenav
