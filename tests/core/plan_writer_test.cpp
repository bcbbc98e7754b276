// The divenav-plan writer: what it writes reads back as the same plan, field by field, for a plan
// with levels, one with a route (levels derived), and the examples in docs/examples.
#include <gtest/gtest.h>

#include "plan/plan_file.hpp"
#include "plan/plan_writer.hpp"
#include "support/test_paths.hpp"

namespace divenav {
namespace {

const char* kPlan = R"({
  "divenav_plan": 1, "water": "fresh", "salinity_kg_l": 1.012, "surface_pressure_hpa": 950,
  "model": {"name": "buhlmann", "gf_low": 35, "gf_high": 80},
  "descent_m_min": 20, "ascent_m_min": 10, "ascent_last_6m_m_min": 4,
  "last_stop_m": 6, "stop_step_m": 3, "deco_step_s": 30, "switch_ppo2_bar": 1.5,
  "switch_stop_s": 120, "sac_l_min": {"bottom": 18, "deco": 15},
  "reserve": {"sac_factor": 3, "problem_min": 2},
  "gases": [{"o2": 0.18, "he": 0.35, "cylinder_l": 24, "pressure_bar": 220},
            {"o2": 0.5, "cylinder_l": 7, "pressure_bar": 190}],
  "levels": [{"depth_m": 45, "minutes": 20}, {"depth_m": 30, "minutes": 32.5}],
  "route": {"origin": {"lat": -8.5, "lon": 115.25}, "stride_m": 0.85, "swim_mps": 0.35,
            "current": {"mps": 0.15, "towards_deg": 200},
            "uncertainty": {"heading_bias_deg": 2.5, "stride_sd_m": 0.04},
            "legs": [{"course_deg": 10, "distance_m": 120, "depth_m": 45},
                     {"course_deg": 190, "distance_m": 80.5, "depth_m": 30}]},
  "device": "/tmp/profile.json"
})";

void expect_same(const DivePlan& a, const DivePlan& b) {
  EXPECT_DOUBLE_EQ(a.deco.water.density_kg_l, b.deco.water.density_kg_l);
  EXPECT_NEAR(a.deco.water.surface_pressure_bar, b.deco.water.surface_pressure_bar, 1e-12);
  EXPECT_NEAR(a.deco.gf.low, b.deco.gf.low, 1e-12);
  EXPECT_NEAR(a.deco.gf.high, b.deco.gf.high, 1e-12);
  EXPECT_DOUBLE_EQ(a.deco.descent_m_min, b.deco.descent_m_min);
  EXPECT_DOUBLE_EQ(a.deco.ascent_m_min, b.deco.ascent_m_min);
  EXPECT_DOUBLE_EQ(a.deco.ascent_last_6m_m_min, b.deco.ascent_last_6m_m_min);
  EXPECT_DOUBLE_EQ(a.deco.last_stop_m, b.deco.last_stop_m);
  EXPECT_DOUBLE_EQ(a.deco.stop_step_m, b.deco.stop_step_m);
  EXPECT_DOUBLE_EQ(a.deco.deco_step_s, b.deco.deco_step_s);
  EXPECT_DOUBLE_EQ(a.deco.switch_ppo2_bar, b.deco.switch_ppo2_bar);
  EXPECT_DOUBLE_EQ(a.deco.switch_stop_s, b.deco.switch_stop_s);
  EXPECT_DOUBLE_EQ(a.gas.bottom_sac_l_min, b.gas.bottom_sac_l_min);
  EXPECT_DOUBLE_EQ(a.gas.deco_sac_l_min, b.gas.deco_sac_l_min);
  EXPECT_DOUBLE_EQ(a.gas.reserve_sac_factor, b.gas.reserve_sac_factor);
  EXPECT_DOUBLE_EQ(a.gas.problem_min, b.gas.problem_min);
  ASSERT_EQ(a.deco.gases.size(), b.deco.gases.size());
  for (std::size_t i = 0; i < a.deco.gases.size(); ++i) {
    EXPECT_DOUBLE_EQ(a.deco.gases[i].o2, b.deco.gases[i].o2);
    EXPECT_DOUBLE_EQ(a.deco.gases[i].he, b.deco.gases[i].he);
    EXPECT_DOUBLE_EQ(a.cylinders[i].volume_l, b.cylinders[i].volume_l);
    EXPECT_DOUBLE_EQ(a.cylinders[i].pressure_bar, b.cylinders[i].pressure_bar);
  }
  EXPECT_EQ(a.levels_from_route, b.levels_from_route);
  ASSERT_EQ(a.levels.size(), b.levels.size());
  for (std::size_t i = 0; i < a.levels.size(); ++i) {
    EXPECT_DOUBLE_EQ(a.levels[i].depth_m, b.levels[i].depth_m);
    EXPECT_NEAR(a.levels[i].runtime_end_s, b.levels[i].runtime_end_s, 1e-9);
  }
  ASSERT_EQ(a.route.has_value(), b.route.has_value());
  if (a.route) {
    const PlanRoute& r = *a.route;
    const PlanRoute& s = *b.route;
    ASSERT_EQ(r.origin.has_value(), s.origin.has_value());
    if (r.origin) {
      EXPECT_DOUBLE_EQ(r.origin->lat_deg, s.origin->lat_deg);
      EXPECT_DOUBLE_EQ(r.origin->lon_deg, s.origin->lon_deg);
    }
    EXPECT_DOUBLE_EQ(r.stride_m, s.stride_m);
    EXPECT_DOUBLE_EQ(r.swim_mps, s.swim_mps);
    EXPECT_DOUBLE_EQ(r.current.speed_mps, s.current.speed_mps);
    EXPECT_DOUBLE_EQ(r.current.towards_deg, s.current.towards_deg);
    EXPECT_EQ(r.heading_bias_deg, s.heading_bias_deg);
    EXPECT_EQ(r.heading_leg_deg, s.heading_leg_deg);
    EXPECT_EQ(r.stride_sd_m, s.stride_sd_m);
    EXPECT_EQ(r.current_sigma_mps, s.current_sigma_mps);
    ASSERT_EQ(r.legs.size(), s.legs.size());
    for (std::size_t i = 0; i < r.legs.size(); ++i) {
      EXPECT_DOUBLE_EQ(r.legs[i].course_deg, s.legs[i].course_deg);
      EXPECT_DOUBLE_EQ(r.legs[i].distance_m, s.legs[i].distance_m);
      EXPECT_DOUBLE_EQ(r.legs[i].depth_m, s.legs[i].depth_m);
    }
  }
  EXPECT_EQ(a.device_profile, b.device_profile);
  EXPECT_EQ(a.diver_profile, b.diver_profile);
}

TEST(PlanWriter, WhatItWritesReadsBackAsTheSamePlan) {
  const DivePlan plan = parse_dive_plan(kPlan, "plan.json");
  ASSERT_FALSE(plan.levels_from_route);
  const std::string text = format_dive_plan(plan);
  const DivePlan again = parse_dive_plan(text, "written.json");
  expect_same(plan, again);
  EXPECT_EQ(format_dive_plan(again), text);  // a fixed point: writing again changes nothing
  EXPECT_DOUBLE_EQ(again.deco.water.density_kg_l, 1.012);  // neither salt's nor fresh's default
}

TEST(PlanWriter, ARouteOnlyPlanKeepsItsLevelsDerived) {
  std::string text = kPlan;
  const auto from = text.find("  \"levels\"");
  text.erase(from, text.find("  \"route\"") - from);
  const DivePlan plan = parse_dive_plan(text, "plan.json");
  ASSERT_TRUE(plan.levels_from_route);
  const std::string written = format_dive_plan(plan);
  EXPECT_EQ(written.find("\"levels\""), std::string::npos);  // derived again on reading
  expect_same(plan, parse_dive_plan(written, "written.json"));
}

TEST(PlanWriter, TheDocumentedExamplesRoundTrip) {
  for (const char* name : {"plan_square.json", "plan_testmetric.json"}) {
    // tests/data -> the repository's docs/examples
    const auto path = std::filesystem::path(DIVENAV_TEST_DATA).parent_path().parent_path() /
                      "docs" / "examples" / name;
    const DivePlan plan = load_dive_plan(path);
    expect_same(plan, parse_dive_plan(format_dive_plan(plan), name));
  }
}

TEST(PlanWriter, WritesAFileThePlanReaderLoads) {
  const auto dir = test::scratch_dir("plan_writer");
  const DivePlan plan = parse_dive_plan(kPlan, "plan.json");
  write_dive_plan(dir / "plan.json", plan);
  expect_same(plan, load_dive_plan(dir / "plan.json"));
}

}  // namespace
}  // namespace divenav
