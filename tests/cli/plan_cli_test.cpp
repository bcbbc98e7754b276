// divenav plan end to end: plan.json with the issue's fields, a GDAL-readable route.gpx, the
// slate, and errors with line and column.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/file_text.hpp"
#include "support/test_paths.hpp"

namespace divenav {
namespace {

// The same plan as docs/examples/plan_square.json: a 100 m square in a 0.1 m/s current.
const char* kSquarePlan = R"({
  "divenav_plan": 1,
  "water": "salt",
  "surface_pressure_hpa": 1013.25,
  "model": {"name": "buhlmann", "gf_low": 30, "gf_high": 85},
  "descent_m_min": 18, "ascent_m_min": 9, "ascent_last_6m_m_min": 3,
  "last_stop_m": 3, "stop_step_m": 3, "deco_step_s": 60, "switch_ppo2_bar": 1.6,
  "sac_l_min": {"bottom": 20, "deco": 17},
  "gases": [{"o2": 0.32, "he": 0.0, "cylinder_l": 12, "pressure_bar": 200}],
  "route": {
    "origin": {"lat": 43.2105, "lon": 5.3372},
    "stride_m": 0.9, "swim_mps": 0.4,
    "current": {"mps": 0.1, "towards_deg": 90},
    "uncertainty": {"heading_bias_deg": 3, "heading_leg_deg": 5, "stride_sd_m": 0.05, "current_mps": 0.03},
    "legs": [
      {"course_deg": 0, "distance_m": 100, "depth_m": 18},
      {"course_deg": 90, "distance_m": 100, "depth_m": 18},
      {"course_deg": 180, "distance_m": 100, "depth_m": 15},
      {"course_deg": 270, "distance_m": 100, "depth_m": 12}
    ]
  }
}
)";

std::filesystem::path example_plan() {
  const auto dir = test::scratch_dir("plan_cli_input");
  const auto path = dir / "plan_square.json";
  std::ofstream(path) << kSquarePlan;
  return path;
}

TEST(PlanCli, WritesPlanJsonRouteAndSlate) {
  const auto dir = test::scratch_dir("plan_cli");
  std::string output;
  ASSERT_EQ(
      test::run_divenav("plan " + example_plan().string() + " --out " + dir.string(), &output), 0)
      << output;
  const auto plan = nlohmann::json::parse(read_file_text(dir / "plan.json"));
  for (const char* key : {"runtime_s", "ndl_min", "stops", "gas_switches", "gas_used_l",
                          "end_pressure_bar", "cylinders", "legs"}) {
    EXPECT_TRUE(plan.contains(key)) << key;
  }
  ASSERT_EQ(plan["legs"].size(), 4u);
  const auto& first = plan["legs"][0];
  EXPECT_NEAR(first["steer_deg"].get<double>(), 345.52, 0.01);
  EXPECT_NEAR(first["reciprocal_deg"].get<double>(), 165.52, 0.01);
  EXPECT_NEAR(first["time_s"].get<double>(), 258.2, 0.1);
  EXPECT_NEAR(first["kicks"].get<double>(), 0.4 * 258.2 / 0.9, 0.1);
  for (const auto& leg : plan["legs"]) {
    EXPECT_GT(leg["ellipse95_end"]["semi_major_m"].get<double>(), 0.0);
    EXPECT_GE(leg["ellipse95_end"]["semi_major_m"].get<double>(),
              leg["ellipse95_end"]["semi_minor_m"].get<double>());
  }
  EXPECT_GT(plan["ndl_min"].get<int>(), 20);
  EXPECT_GT(plan["cylinders"][0]["gas_used_l"].get<double>(), 100.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "route.gpx"));
#if DIVENAV_HAS_WINDOW
  EXPECT_GT(std::filesystem::file_size(dir / "slate.pdf"), 1000u);
  EXPECT_GT(std::filesystem::file_size(dir / "slate.png"), 10000u);
#endif
}

TEST(PlanCli, RouteGpxIsReadableByGdal) {
  if (std::system("command -v ogrinfo > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "ogrinfo (gdal-bin) not installed: GDAL check of route.gpx skipped";
  const auto dir = test::scratch_dir("plan_cli_gdal");
  std::string output;
  ASSERT_EQ(test::run_divenav(
                "plan " + example_plan().string() + " --no-slate --out " + dir.string(), &output),
            0)
      << output;
  const auto listing = dir / "ogrinfo.txt";
  ASSERT_EQ(std::system(("ogrinfo -ro -al " + (dir / "route.gpx").string() + " routes > " +
                         listing.string() + " 2>&1")
                            .c_str()),
            0);
  const std::string text = read_file_text(listing);
  EXPECT_NE(text.find("Feature Count: 1"), std::string::npos) << text;
  EXPECT_NE(text.find("LINESTRING"), std::string::npos) << text;
  const auto points = dir / "ogrinfo_points.txt";
  ASSERT_EQ(std::system(("ogrinfo -ro -so " + (dir / "route.gpx").string() + " route_points > " +
                         points.string() + " 2>&1")
                            .c_str()),
            0);
  EXPECT_NE(read_file_text(points).find("Feature Count: 5"), std::string::npos)
      << read_file_text(points);
}

TEST(PlanCli, BadPlanNamesFileLineAndColumn) {
  const auto dir = test::scratch_dir("plan_cli_bad");
  std::string text = read_file_text(example_plan());
  text.replace(text.find("\"deco_step_s\""), 13, "\"deco_steps\"");
  const auto bad = dir / "bad.json";
  std::ofstream(bad) << text;
  std::string output;
  EXPECT_EQ(test::run_divenav("plan " + bad.string() + " --out " + (dir / "out").string(), &output),
            1);
  EXPECT_NE(output.find(bad.string() + ":7:"), std::string::npos) << output;
  EXPECT_NE(output.find("unknown key 'deco_steps'"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "plan.json"));
}

}  // namespace
}  // namespace divenav

namespace divenav {
namespace {

TEST(PlanCli, KickCalibrationFeedsThePlan) {
  const auto dir = test::scratch_dir("plan_cli_kicks");
  std::string output;
  // 50 m line out and back twice: 50, 52, 48, 50 kicks -> mean of 50/n.
  ASSERT_EQ(test::run_divenav("calibrate-kicks --line 50 --kicks 50,52,48,50 --out " +
                                  (dir / "diver.json").string(),
                              &output),
            0)
      << output;
  const auto diver = nlohmann::json::parse(read_file_text(dir / "diver.json"));
  const double mean = (1.0 + 50.0 / 52.0 + 50.0 / 48.0 + 1.0) / 4.0;
  EXPECT_NEAR(diver["stride_m"].get<double>(), mean, 1e-12);
  EXPECT_GT(diver["stride_sd_m"].get<double>(), 0.02);
  ASSERT_EQ(test::run_divenav("plan " + example_plan().string() + " --no-slate --diver " +
                                  (dir / "diver.json").string() + " --out " + dir.string(),
                              &output),
            0)
      << output;
  const auto plan = nlohmann::json::parse(read_file_text(dir / "plan.json"));
  EXPECT_NEAR(plan["stride_m"].get<double>(), mean, 1e-12);
  EXPECT_NEAR(plan["legs"][0]["kicks"].get<double>(), 0.4 * 258.2 / mean, 0.2);
  // The plan's own stride_sd_m (0.05 m) wins over the profile's spread.
  EXPECT_NEAR(plan["uncertainty"]["stride_relative"].get<double>(), 0.05 / mean, 1e-9);
}

TEST(PlanCli, RehearsalReportsPredictedAgainstAchievedPerLeg) {
  const auto dir = test::scratch_dir("plan_cli_rehearse");
  // A kick cadence the pipeline's kick detector sees well: 0.6 m/s at 0.8 m per kick = 0.75 Hz.
  std::string text = read_file_text(example_plan());
  text.replace(text.find("\"stride_m\": 0.9, \"swim_mps\": 0.4"), 32,
               "\"stride_m\": 0.8, \"swim_mps\": 0.6");
  const auto plan_path = dir / "fast.json";
  std::ofstream(plan_path) << text;
  std::string output;
  ASSERT_EQ(test::run_divenav("plan " + plan_path.string() +
                                  " --no-slate --rehearse --seed 2 --out " + dir.string(),
                              &output),
            0)
      << output;
  const std::string csv = read_file_text(dir / "rehearsal.csv");
  std::stringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  int legs = 0;
  while (std::getline(lines, line)) {
    ++legs;
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 12u) << line;
    // The simulated diver follows the plan's headings in the plan's current: the true turn point
    // is within a few metres of the planned one (turn and speed ramps only; no heading error).
    EXPECT_LT(v[8], 15.0) << line;
    // And the reconstruction is near the truth (entry and exit fixes, known stride).
    EXPECT_LT(v[9], 30.0) << line;
  }
  EXPECT_EQ(legs, 4);
  EXPECT_TRUE(std::filesystem::exists(dir / "rehearsal" / "log.csv"));
}

}  // namespace
}  // namespace divenav

namespace divenav {
namespace {

TEST(PlanCli, ProcessTakesTheStrideFromADiverProfile) {
  const auto dir = test::scratch_dir("plan_cli_process_diver");
  std::string output;
  ASSERT_EQ(test::run_divenav(
                "calibrate-kicks --line 40 --kicks 50,50 --out " + (dir / "diver.json").string(),
                &output),
            0)
      << output;
  ASSERT_EQ(test::run_divenav(
                "simulate --scenario dive --duration 600 --rate 20 --seed 4 --out " + dir.string(),
                &output),
            0)
      << output;
  ASSERT_EQ(test::run_divenav("process " + (dir / "log.csv").string() + " --quiet --diver " +
                                  (dir / "diver.json").string() + " --out " + dir.string(),
                              &output),
            0)
      << output;
  // The profile's stride (40/50 = 0.8 m, no spread: the 2 % floor) is the smoother's prior: the
  // estimate stays near it and far more certain than with the default prior (0.85 ± 0.12 m).
  const auto summary = nlohmann::json::parse(read_file_text(dir / "summary.json"));
  ASSERT_TRUE(summary.contains("stride_m")) << summary.dump();
  const double with_profile = summary["stride_m"]["sigma"].get<double>();
  EXPECT_NEAR(summary["stride_m"]["value"].get<double>(), 0.8, 0.1);
  const auto plain = dir / "plain";
  ASSERT_EQ(
      test::run_divenav(
          "process " + (dir / "log.csv").string() + " --quiet --out " + plain.string(), &output),
      0)
      << output;
  const auto plain_summary = nlohmann::json::parse(read_file_text(plain / "summary.json"));
  EXPECT_LT(with_profile, 0.5 * plain_summary["stride_m"]["sigma"].get<double>());
  EXPECT_NE(test::run_divenav("process " + (dir / "log.csv").string() + " --stride 0.8 --diver " +
                                  (dir / "diver.json").string() + " --out " + dir.string(),
                              &output),
            0);
  EXPECT_NE(output.find("excludes"), std::string::npos) << output;
}

}  // namespace
}  // namespace divenav

namespace divenav {
namespace {

TEST(PlanCli, KickCalibrationFromTheLogOfAnOutAndBackSwim) {
  // The simulator swims a 60 m line out and back twice at 0.8 m per kick (no current); the
  // pipeline counts each leg's kicks from the log.
  const auto dir = test::scratch_dir("plan_cli_kicks_log");
  auto plan = nlohmann::json::parse(read_file_text(example_plan()));
  plan["route"]["stride_m"] = 0.8;
  plan["route"]["swim_mps"] = 0.6;
  plan["route"]["current"]["mps"] = 0.0;
  plan["route"]["legs"] = nlohmann::json::array();
  for (const double course : {0.0, 180.0, 0.0, 180.0})
    plan["route"]["legs"].push_back({{"course_deg", course}, {"distance_m", 60}, {"depth_m", 15}});
  const std::string text = plan.dump(2);
  const auto plan_path = dir / "line.json";
  std::ofstream(plan_path) << text;
  std::string output;
  ASSERT_EQ(test::run_divenav("plan " + plan_path.string() +
                                  " --no-slate --rehearse --seed 3 --out " + dir.string(),
                              &output),
            0)
      << output;
  ASSERT_EQ(test::run_divenav("calibrate-kicks " + (dir / "rehearsal" / "log.csv").string() +
                                  " --line 60 --out " + (dir / "diver.json").string(),
                              &output),
            0)
      << output;
  const auto diver = nlohmann::json::parse(read_file_text(dir / "diver.json"));
  EXPECT_EQ(diver["legs_kicks"].size(), 4u) << diver.dump();
  EXPECT_NEAR(diver["stride_m"].get<double>(), 0.8, 0.05 * 0.8) << diver.dump();
}

}  // namespace
}  // namespace divenav
