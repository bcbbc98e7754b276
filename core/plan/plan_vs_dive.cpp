#include "plan/plan_vs_dive.hpp"

#include <algorithm>

namespace divenav {

Eigen::Vector2d track_position_at(const Track& track, double t_s) {
  const auto& t = track.t_s;
  if (t_s <= t.front()) return track.position_enu_m.front().head<2>();
  if (t_s >= t.back()) return track.position_enu_m.back().head<2>();
  const std::size_t hi =
      static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), t_s) - t.begin());
  const std::size_t lo = hi - 1;
  const double span = t[hi] - t[lo];
  const double w = span > 0.0 ? (t_s - t[lo]) / span : 0.0;
  return ((1.0 - w) * track.position_enu_m[lo] + w * track.position_enu_m[hi]).head<2>();
}

std::optional<PlanDiveComparison> compare_plan_with_track(const PlanOutcome& outcome,
                                                          const DecoSettings& deco,
                                                          const Track& track,
                                                          double submerged_depth_m) {
  if (outcome.legs.empty() || track.size() < 2) return std::nullopt;
  const auto under = std::find_if(track.depth_m.begin(), track.depth_m.end(),
                                  [&](double d) { return d >= submerged_depth_m; });
  if (under == track.depth_m.end()) return std::nullopt;
  PlanDiveComparison out;
  out.submerged_s = track.t_s[static_cast<std::size_t>(under - track.depth_m.begin())];
  // The same runtimes as levels_from_route: travel between depths, then each leg's swim.
  double runtime_s = 0.0;
  double depth_m = 0.0;
  double weighted_time_s = 0.0;
  Eigen::Vector2d weighted_drift_m = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < outcome.legs.size(); ++k) {
    const LegSolution& leg = outcome.legs[k];
    const double change_m = leg.depth_m - depth_m;
    runtime_s += change_m > 0.0 ? change_m / (deco.descent_m_min / 60.0)
                                : -change_m / (deco.ascent_m_min / 60.0);
    depth_m = leg.depth_m;
    const double start_s = out.submerged_s + runtime_s;
    runtime_s += leg.time_s;
    const double end_s = out.submerged_s + runtime_s;
    if (k == 0) {
      out.route_start_s = start_s;
      out.anchor_en_m = track_position_at(track, start_s);
    }
    if (end_s > track.t_s.back()) break;  // the dive ended before this turn point
    LegDrift drift;
    drift.start_s = start_s;
    drift.end_s = end_s;
    drift.planned_end_en_m = out.anchor_en_m + leg.end_en_m;
    drift.reconstructed_end_en_m = track_position_at(track, end_s);
    drift.end_offset_en_m = drift.reconstructed_end_en_m - drift.planned_end_en_m;
    const Eigen::Vector2d swum = drift.reconstructed_end_en_m - track_position_at(track, start_s);
    drift.leg_drift_en_m = swum - (leg.end_en_m - leg.start_en_m);
    drift.current_en_mps = leg.time_s > 0.0 ? Eigen::Vector2d(drift.leg_drift_en_m / leg.time_s)
                                            : Eigen::Vector2d::Zero();
    if (k < outcome.ellipses.size()) {
      const TurnPointError& e = outcome.ellipses[k];
      drift.inside_ellipse95 =
          inside_ellipse_95(e.covariance_m2, drift.end_offset_en_m - e.mean_offset_en_m);
    }
    weighted_drift_m += drift.leg_drift_en_m;
    weighted_time_s += leg.time_s;
    out.legs.push_back(drift);
  }
  if (weighted_time_s > 0.0) out.extra_current_en_mps = weighted_drift_m / weighted_time_s;
  return out;
}

}  // namespace divenav
