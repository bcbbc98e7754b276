#pragma once
// A planned route against the track of the dive that swam it (issue 13, "plan → dive → review"):
// for each leg, where the plan put its end, where the reconstruction puts the diver at the
// planned time, and the leg's own drift — its reconstructed displacement minus the planned one —
// with the current that drift implies, an estimate for the next plan. As in the rehearsal
// (plan_rehearsal.hpp), both are measured from where the first leg starts: the route starts at
// the bottom of the planned descent after the diver first goes under, and is anchored at the
// track's position then (the drift at the surface and on the descent is not in the plan).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "plan/plan_outcome.hpp"
#include "track/track.hpp"

namespace divenav {

struct LegDrift {
  double start_s = 0.0;  // track time of the leg's planned start
  double end_s = 0.0;    // and end
  Eigen::Vector2d planned_end_en_m = Eigen::Vector2d::Zero();  // in the track's frame
  Eigen::Vector2d reconstructed_end_en_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d end_offset_en_m = Eigen::Vector2d::Zero();  // reconstructed − planned
  // (reconstructed end − reconstructed start) − (planned end − planned start)
  Eigen::Vector2d leg_drift_en_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d current_en_mps = Eigen::Vector2d::Zero();  // leg drift / leg time
  // The end offset lies inside the plan's 95 % ellipse at this turn point.
  bool inside_ellipse95 = false;
};

struct PlanDiveComparison {
  double submerged_s = 0.0;    // first track time at or below `submerged_depth_m`
  double route_start_s = 0.0;  // where the first leg starts (after the planned descent)
  Eigen::Vector2d anchor_en_m = Eigen::Vector2d::Zero();  // the track's position then
  std::vector<LegDrift> legs;                             // the legs that end within the track
  // Time-weighted mean of the legs' currents: the water's motion the plan did not include.
  std::optional<Eigen::Vector2d> extra_current_en_mps;
};

// nullopt when the track never goes below `submerged_depth_m` or the plan has no legs.
[[nodiscard]] std::optional<PlanDiveComparison> compare_plan_with_track(
    const PlanOutcome& outcome, const DecoSettings& deco, const Track& track,
    double submerged_depth_m = 1.0);

// Where the track is at time `t_s` (linear between samples, clamped to its ends).
[[nodiscard]] Eigen::Vector2d track_position_at(const Track& track, double t_s);

}  // namespace divenav
