// The divenav-plan JSON reader: a full plan, defaults, and errors at the right line and column.
#include <gtest/gtest.h>

#include <string>

#include "io/input_error.hpp"
#include "plan/json_locations.hpp"
#include "plan/plan_error.hpp"
#include "plan/plan_file.hpp"

namespace divenav {
namespace {

const char* kPlan = R"({
  "divenav_plan": 1, "water": "salt", "surface_pressure_hpa": 1013.25,
  "model": {"name": "buhlmann", "gf_low": 30, "gf_high": 85},
  "descent_m_min": 18, "ascent_m_min": 9, "ascent_last_6m_m_min": 3,
  "last_stop_m": 3, "stop_step_m": 3, "deco_step_s": 60, "switch_ppo2_bar": 1.6,
  "sac_l_min": {"bottom": 20, "deco": 17},
  "gases": [{"o2": 0.21, "he": 0.0, "cylinder_l": 12, "pressure_bar": 200},
            {"o2": 0.5, "cylinder_l": 7, "pressure_bar": 200}],
  "route": {"origin": {"lat": 43.2, "lon": 5.3}, "stride_m": 1.0, "swim_mps": 0.4,
            "current": {"mps": 0.1, "towards_deg": 90},
            "legs": [{"course_deg": 0, "distance_m": 100, "depth_m": 18},
                     {"course_deg": 180, "distance_m": 100, "depth_m": 15}]}
})";

TEST(PlanFile, ReadsEveryFieldAndDerivesLevelsFromTheRoute) {
  const DivePlan p = parse_dive_plan(kPlan, "plan.json");
  EXPECT_DOUBLE_EQ(p.deco.gf.low, 0.30);
  EXPECT_DOUBLE_EQ(p.deco.gf.high, 0.85);
  EXPECT_DOUBLE_EQ(p.deco.water.density_kg_l, 1.03);
  EXPECT_DOUBLE_EQ(p.deco.ascent_last_6m_m_min, 3.0);
  ASSERT_EQ(p.deco.gases.size(), 2u);
  EXPECT_DOUBLE_EQ(p.deco.gases[1].he, 0.0);
  EXPECT_DOUBLE_EQ(p.cylinders[1].volume_l, 7.0);
  ASSERT_TRUE(p.route && p.route->origin);
  EXPECT_DOUBLE_EQ(p.route->current.towards_deg, 90.0);
  ASSERT_TRUE(p.levels_from_route);
  ASSERT_EQ(p.levels.size(), 2u);
  // Descent 18 m at 18 m/min, then the first leg's 258.2 s; then 3 m up at 9 m/min and back.
  const double leg_s = 100.0 / (0.4 * std::sqrt(1.0 - 0.0625));
  EXPECT_NEAR(p.levels[0].runtime_end_s, 60.0 + leg_s, 1e-9);
  EXPECT_NEAR(p.levels[1].runtime_end_s, 60.0 + 20.0 + 2.0 * leg_s, 1e-9);
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_dive_plan(text, "plan.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string with(const std::string& from, const std::string& to) {
  std::string text = kPlan;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(PlanFile, UnknownKeyIsNamedAtItsLineAndColumn) {
  const std::string e = error_of(with(R"("deco_step_s": 60)", R"("deco_stepp_s": 60)"));
  EXPECT_NE(e.find("plan.json:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'deco_stepp_s'"), std::string::npos) << e;
  const std::string nested = error_of(with(R"("depth_m": 15})", R"("depth_m": 15, "speed": 2})"));
  EXPECT_NE(nested.find("plan.json:12:"), std::string::npos) << nested;
  EXPECT_NE(nested.find("route.legs[1]"), std::string::npos) << nested;
}

TEST(PlanFile, BadValuesAreNamedAtTheValue) {
  const std::string range = error_of(with(R"("gf_high": 85)", R"("gf_high": 850)"));
  EXPECT_NE(range.find("plan.json:3:"), std::string::npos) << range;
  EXPECT_NE(range.find("model.gf_high = 850"), std::string::npos) << range;
  const std::string type = error_of(with(R"("o2": 0.5)", R"("o2": "half")"));
  EXPECT_NE(type.find("plan.json:8:20:"), std::string::npos) << type;
  EXPECT_NE(type.find("gases[1].o2 must be a number"), std::string::npos) << type;
  const std::string word = error_of(with(R"("water": "salt")", R"("water": "brine")"));
  EXPECT_NE(word.find("plan.json:2:"), std::string::npos) << word;
  const std::string mix = error_of(with(R"("o2": 0.5,)", R"("o2": 0.5, "he": 0.6,)"));
  EXPECT_NE(mix.find("o2 + he exceeds 1"), std::string::npos) << mix;
}

TEST(PlanFile, ModelRefusalsPointAtTheValue) {
  // A cross current stronger than the swimmer: the first leg's course is named.
  const std::string e = error_of(with(R"("mps": 0.1)", R"("mps": 0.5)"));
  EXPECT_NE(e.find("plan.json:11:37:"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot be held"), std::string::npos) << e;
}

TEST(PlanFile, MalformedJsonGivesTheParserPosition) {
  const std::string e = error_of(with(R"("stop_step_m": 3,)", R"("stop_step_m": 3,,)"));
  EXPECT_NE(e.find("plan.json:5:"), std::string::npos) << e;
}

TEST(PlanFile, NeedsLevelsOrARoute) {
  const std::string e = error_of(R"({"divenav_plan": 1, "model": {"name": "buhlmann",
    "gf_low": 50, "gf_high": 80}, "gases": [{"o2": 0.21, "cylinder_l": 12, "pressure_bar": 200}]})");
  EXPECT_NE(e.find("needs 'levels' or a 'route'"), std::string::npos) << e;
}

TEST(PlanFile, LocationsOfNestedValues) {
  const JsonLocations loc("{\n  \"a\": [1,\n   {\"b\": true}]\n}");
  EXPECT_EQ(loc.value("/a/1/b").line, 3u);
  EXPECT_EQ(loc.value("/a/1/b").column, 10u);
  EXPECT_EQ(loc.key("/a/1/b").column, 5u);
  EXPECT_EQ(loc.value("/a/0").column, 9u);
  EXPECT_EQ(loc.value("/a/7").line, 2u);  // missing: the nearest ancestor
}

// Found by fuzz_plan_file: a number beyond a double (nlohmann's out_of_range, not a
// parse_error) escaped every catch and ended the program. Now an InputError at its place.
TEST(PlanFile, ANumberBeyondADoubleIsAnInputErrorAtItsPlace) {
  EXPECT_EQ(error_of("{\n  \"divenav_plan\": 1,\n  \"water\": 2e1013\n}"),
            "plan.json:3:12: not valid JSON: [json.exception.out_of_range.406] number overflow "
            "parsing '2e1013'");
}

}  // namespace
}  // namespace divenav
