// A planned route against a track: a track that swims the plan exactly gives no drift; one
// carried by an extra current gives that current back, leg by leg; turn points after the dive's
// end are left out.
#include <gtest/gtest.h>

#include "plan/plan_outcome.hpp"
#include "plan/plan_vs_dive.hpp"

namespace divenav {
namespace {

const char* kSquare = R"({"divenav_plan": 1,
  "model": {"name": "buhlmann", "gf_low": 30, "gf_high": 85}, "descent_m_min": 18,
  "gases": [{"o2": 0.21, "cylinder_l": 12, "pressure_bar": 200}],
  "route": {"stride_m": 1.0, "swim_mps": 0.4, "current": {"mps": 0.1, "towards_deg": 90},
            "legs": [{"course_deg": 0, "distance_m": 100, "depth_m": 9},
                     {"course_deg": 90, "distance_m": 100, "depth_m": 9},
                     {"course_deg": 180, "distance_m": 100, "depth_m": 9}]}})";

// 10 s at the surface, then under; the planned descent (9 m at 18 m/min: 30 s) in place, then each
// leg as planned plus `extra` m/s of water motion from the route's start; 1 Hz; `anchor` offsets it
// all.
Track swim(const DivePlan& plan, const PlanOutcome& outcome, const Eigen::Vector2d& extra,
           const Eigen::Vector2d& anchor, double end_s) {
  Track track;
  const double start_s = 10.0 + 30.0;
  for (double t = 0.0; t <= end_s; t += 1.0) {
    Eigen::Vector2d en = Eigen::Vector2d::Zero();
    double elapsed = t - start_s;
    for (const LegSolution& leg : outcome.legs) {
      if (elapsed <= 0.0) break;
      const double f = std::min(elapsed / leg.time_s, 1.0);
      en = leg.start_en_m + f * (leg.end_en_m - leg.start_en_m);
      elapsed -= leg.time_s;
    }
    en += extra * std::max(0.0, t - start_s);
    track.t_s.push_back(t);
    track.position_enu_m.push_back({anchor.x() + en.x(), anchor.y() + en.y(), 0.0});
    track.depth_m.push_back(t < 10.0 ? 0.0 : 9.0);  // under at 10 s
  }
  (void)plan;
  return track;
}

TEST(PlanVsDive, ATrackThatSwimsThePlanHasNoDrift) {
  const DivePlan plan = parse_dive_plan(kSquare, "plan.json");
  const PlanOutcome outcome = evaluate_plan(plan, {});
  const Eigen::Vector2d anchor(12.0, -7.0);
  const Track track = swim(plan, outcome, Eigen::Vector2d::Zero(), anchor, 2000.0);
  const auto c = compare_plan_with_track(outcome, plan.deco, track);
  ASSERT_TRUE(c.has_value());
  EXPECT_DOUBLE_EQ(c->submerged_s, 10.0);
  EXPECT_NEAR(c->anchor_en_m.x(), 12.0, 1e-9);
  EXPECT_NEAR(c->route_start_s, c->submerged_s + 30.0, 1e-9);
  ASSERT_EQ(c->legs.size(), 3u);
  for (const LegDrift& leg : c->legs) EXPECT_LT(leg.leg_drift_en_m.norm(), 0.5);
}

TEST(PlanVsDive, AnExtraCurrentIsFoundLegByLeg) {
  const DivePlan plan = parse_dive_plan(kSquare, "plan.json");
  const PlanOutcome outcome = evaluate_plan(plan, {});
  const Eigen::Vector2d extra(0.03, -0.02);
  const Track track = swim(plan, outcome, extra, Eigen::Vector2d::Zero(), 2000.0);
  const auto c = compare_plan_with_track(outcome, plan.deco, track);
  ASSERT_TRUE(c.has_value());
  ASSERT_EQ(c->legs.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    // The leg's own drift is the extra current over its time (to the 1 s sampling).
    EXPECT_NEAR(c->legs[k].current_en_mps.x(), 0.03, 0.002) << k;
    EXPECT_NEAR(c->legs[k].current_en_mps.y(), -0.02, 0.002) << k;
  }
  ASSERT_TRUE(c->extra_current_en_mps.has_value());
  EXPECT_NEAR(c->extra_current_en_mps->x(), 0.03, 0.002);
  // The end offsets add up: the last turn point is off by the current over the whole route.
  const double route_s = outcome.legs[0].time_s + outcome.legs[1].time_s + outcome.legs[2].time_s;
  EXPECT_NEAR(c->legs[2].end_offset_en_m.x(), 0.03 * route_s, 1.0);
}

TEST(PlanVsDive, TurnPointsAfterTheDiveEndsAreLeftOut) {
  const DivePlan plan = parse_dive_plan(kSquare, "plan.json");
  const PlanOutcome outcome = evaluate_plan(plan, {});
  const double first_end_s = 40.0 + outcome.legs[0].time_s;
  const Track track =
      swim(plan, outcome, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), first_end_s + 20.0);
  const auto c = compare_plan_with_track(outcome, plan.deco, track);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->legs.size(), 1u);
  Track dry = track;
  std::fill(dry.depth_m.begin(), dry.depth_m.end(), 0.2);
  EXPECT_FALSE(compare_plan_with_track(outcome, plan.deco, dry).has_value());
}

}  // namespace
}  // namespace divenav
