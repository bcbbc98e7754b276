// Bühlmann ZHL-16C with gradient factors against the figures of issue 13: Subsurface's planner
// test testMetric (tests/testplan.cpp) and the no-stop limits on air; plus closed forms of the
// tissue equation.
#include <gtest/gtest.h>

#include <cmath>

#include "plan/breathing_gas.hpp"
#include "plan/buhlmann_tissues.hpp"
#include "plan/deco_schedule.hpp"
#include "plan/gas_use.hpp"

namespace divenav {
namespace {

DecoSettings subsurface_test_metric() {
  DecoSettings s;
  s.water = {1.01325, 1.03};
  s.gf = {1.0, 1.0};
  s.descent_m_min = 23.0;
  s.ascent_m_min = 9.144;          // 30 ft/min
  s.ascent_last_6m_m_min = 3.048;  // 10 ft/min
  s.last_stop_m = 6.0;
  s.stop_step_m = 3.0;
  s.deco_step_s = 60.0;
  s.switch_ppo2_bar = 1.6;
  s.gases = {{0.15, 0.45}, {0.36, 0.0}, {1.0, 0.0}};
  return s;
}

TEST(PlanDeco, SubsurfaceTestMetricRuntimeAndSwitches) {
  const DecoSchedule d = plan_decompression(subsurface_test_metric(), {{79.0, 30.0 * 60.0}});
  // Subsurface's compareDecoTime: within 1 % of 109:00 plus 60 s.
  EXPECT_NEAR(d.runtime_s, 109.0 * 60.0, 0.01 * 109.0 * 60.0 + 60.0);
  ASSERT_EQ(d.switches.size(), 2u);
  EXPECT_DOUBLE_EQ(d.switches[0].depth_m, 33.0);
  EXPECT_EQ(d.switches[0].gas, 1);
  EXPECT_DOUBLE_EQ(d.switches[1].depth_m, 6.0);
  EXPECT_EQ(d.switches[1].gas, 2);
  // Last stop at 6 m: nothing shallower, and the stops are on the grid, deepest first.
  ASSERT_FALSE(d.stops.empty());
  EXPECT_DOUBLE_EQ(d.stops.back().depth_m, 6.0);
  for (std::size_t i = 1; i < d.stops.size(); ++i)
    EXPECT_LT(d.stops[i].depth_m, d.stops[i - 1].depth_m);
  for (const auto& s : d.stops) EXPECT_NEAR(std::fmod(s.depth_m, 3.0), 0.0, 1e-9);
}

TEST(PlanDeco, StopsEndOnWholeMinutesOfRuntime) {
  const DecoSchedule d = plan_decompression(subsurface_test_metric(), {{79.0, 30.0 * 60.0}});
  for (const auto& seg : d.segments) {
    if (seg.phase == SegmentPhase::stop && seg.end_s - seg.start_s > 60.0) {
      EXPECT_NEAR(std::fmod(seg.end_s, 60.0), 0.0, 1e-6) << "stop ending at " << seg.end_s;
    }
  }
}

DecoSettings air_gf100(double descent_m_min) {
  DecoSettings s;
  s.water = {1.01325, 1.03};
  s.gf = {1.0, 1.0};
  s.descent_m_min = descent_m_min;
  s.gases = {{0.21, 0.0}};
  return s;
}

TEST(PlanDeco, NoStopLimitsOnAirMatchTheIssueFigures) {
  const auto at18 = no_decompression_limit_min(air_gf100(20.0), 18.0);
  const auto at30 = no_decompression_limit_min(air_gf100(20.0), 30.0);
  ASSERT_TRUE(at18 && at30);
  EXPECT_NEAR(*at18, 57, 2);
  EXPECT_NEAR(*at30, 16, 2);
}

TEST(PlanDeco, LowerGradientFactorsShortenTheLimitAndLengthenTheDeco) {
  DecoSettings conservative = air_gf100(20.0);
  conservative.gf = {0.3, 0.7};
  EXPECT_LT(*no_decompression_limit_min(conservative, 30.0),
            *no_decompression_limit_min(air_gf100(20.0), 30.0));
  DecoSettings tx = subsurface_test_metric();
  const double base = plan_decompression(tx, {{79.0, 1800.0}}).runtime_s;
  tx.gf = {0.3, 0.85};
  EXPECT_GT(plan_decompression(tx, {{79.0, 1800.0}}).runtime_s, base + 600.0);
}

TEST(PlanDeco, NoStopDiveAscendsDirectly) {
  const DecoSchedule d = plan_decompression(air_gf100(18.0), {{18.0, 30.0 * 60.0}});
  EXPECT_TRUE(d.stops.empty());
  // 30 min, then 18 m at 9 m/min up to 6 m and the last 6 m at the same rate.
  EXPECT_NEAR(d.runtime_s, 30.0 * 60.0 + 18.0 / 9.0 * 60.0, 1e-6);
}

TEST(PlanDeco, TissuesApproachTheInspiredPressureWithTheirHalfTimes) {
  // Level exposure: p(t) = p_i + (p0 - p_i) 2^(-t/T); compartment 1 (N2 5 min) after 5 min is
  // half-way from its start to the inspired pressure.
  const double surface = 1.0;
  BuhlmannTissues t(surface);
  const double start = t.n2_bar()[0];
  const double ambient = 4.0;
  t.expose(ambient, ambient, 300.0, {0.21, 0.0});
  const double inspired = (ambient - kWaterVapourBar) * 0.79;
  EXPECT_NEAR(t.n2_bar()[0], inspired + (start - inspired) * 0.5, 1e-12);
  EXPECT_NEAR(t.he_bar()[0], 0.0, 1e-15);
}

TEST(PlanDeco, SchreinerRampMatchesManySmallLevelSteps) {
  BuhlmannTissues ramp(1.01325), steps(1.01325);
  const BreathingGas tx{0.18, 0.45};
  ramp.expose(1.0, 6.0, 300.0, tx);
  const int n = 30000;
  for (int i = 0; i < n; ++i) {
    const double p = 1.0 + 5.0 * (i + 0.5) / n;
    steps.expose(p, p, 300.0 / n, tx);
  }
  for (int i = 0; i < kCompartments; ++i) {
    EXPECT_NEAR(ramp.n2_bar()[i], steps.n2_bar()[i], 1e-6);
    EXPECT_NEAR(ramp.he_bar()[i], steps.he_bar()[i], 1e-6);
  }
}

TEST(PlanDeco, GradientFactorCeilingReducesToBuhlmannWhenEqual) {
  BuhlmannTissues t(1.01325);
  t.expose(5.0, 5.0, 1800.0, {0.21, 0.0});
  EXPECT_NEAR(t.ceiling_bar({0.8, 0.8}, 2.5, 1.01325), t.ceiling_bar(0.8), 1e-12);
  // GF 1: the tolerated tension is the M-value a + p/b of the leading compartment.
  EXPECT_GT(t.ceiling_bar(1.0), 1.01325);
  EXPECT_GT(t.ceiling_bar(0.5), t.ceiling_bar(1.0));
}

TEST(PlanDeco, SwitchDepthIsTheModRoundedToTheStopGrid) {
  const WaterColumn salt{1.01325, 1.03};
  EXPECT_DOUBLE_EQ(switch_depth_m({0.36, 0.0}, 1.6, salt, 3.0), 33.0);
  EXPECT_DOUBLE_EQ(switch_depth_m({1.0, 0.0}, 1.6, salt, 3.0), 6.0);
  EXPECT_DOUBLE_EQ(switch_depth_m({0.5, 0.0}, 1.6, salt, 3.0), 21.0);
}

TEST(PlanDeco, LevelThatCannotBeReachedInItsRuntimeIsRefused) {
  EXPECT_THROW((void)plan_decompression(air_gf100(10.0), {{40.0, 60.0}}), std::invalid_argument);
}

TEST(PlanGas, LevelDiveUsesSacTimesAmbientPressure) {
  DecoSettings s = air_gf100(20.0);
  s.water = {1.0, 1.0};  // 1 bar surface, fresh water: easy figures
  const DecoSchedule d = plan_decompression(s, {{10.0, 20.0 * 60.0}});
  GasUseSettings g;
  g.bottom_sac_l_min = 20.0;
  g.deco_sac_l_min = 20.0;
  g.problem_min = 0.0;
  const auto use = plan_gas_use(d, {{12.0, 200.0}}, s.water, g);
  // Exact: 20 L/min × ∫ p dt over descent, level and ascent (mean pressures of each ramp).
  const double p10 = s.water.pressure_bar(10.0);
  double expected = 0.0;
  for (const auto& seg : d.segments) {
    const double p0 = s.water.pressure_bar(seg.start_depth_m),
                 p1 = s.water.pressure_bar(seg.end_depth_m);
    expected += 20.0 * 0.5 * (p0 + p1) * (seg.end_s - seg.start_s) / 60.0;
  }
  EXPECT_NEAR(use[0].used_l, expected, 1e-9);
  EXPECT_GT(use[0].used_l, 20.0 * 20.0 * 1.0);
  EXPECT_LT(use[0].used_l, 20.0 * 22.0 * p10);
  EXPECT_NEAR(use[0].end_bar, 200.0 - use[0].used_l / 12.0, 1e-9);
  EXPECT_FALSE(use[0].below_reserve);
}

TEST(PlanGas, RockBottomOfTestMetricIsNearSubsurfacesMinimumGas) {
  // Subsurface's testMetric expects a minimum gas of 148 bar in the 36 L bottom cylinder (SAC
  // factor 4, 4 min problem solving, bottom SAC 20 L/min). Ours breathes the bottom SAC on the
  // ascent as well: within 5 %.
  const DecoSettings s = subsurface_test_metric();
  const DecoSchedule d = plan_decompression(s, {{79.0, 1800.0}});
  const auto use = plan_gas_use(d, {{36.0, 232.0}, {11.0, 200.0}, {7.0, 200.0}}, s.water, {});
  EXPECT_NEAR(use[0].reserve_bar, 148.0, 0.05 * 148.0);
  EXPECT_NEAR(use[1].reserve_l, 0.5 * use[1].used_l, 1e-9);
}

TEST(PlanGas, SmallCylinderWarnsBelowRockBottom) {
  const DecoSettings s = air_gf100(20.0);
  const DecoSchedule d = plan_decompression(s, {{30.0, 15.0 * 60.0}});
  const auto use = plan_gas_use(d, {{5.0, 200.0}}, s.water, GasUseSettings{});
  EXPECT_TRUE(use[0].below_reserve);
  // Rock bottom: 4 × 20 L/min × (4 min at 30 m + the ascent).
  EXPECT_GT(use[0].reserve_l, 4.0 * 20.0 * 4.0 * s.water.pressure_bar(30.0));
}

}  // namespace
}  // namespace divenav
