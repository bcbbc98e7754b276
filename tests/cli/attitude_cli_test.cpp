// End-to-end run of `divenav evaluate-attitude` on a simulated dive: the CSV the figure script
// (scripts/attitude_figures.sh) reads, with and without the calibration `process` applies.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/test_paths.hpp"

namespace divenav {
namespace {

// The heading RMSE (fourth field) of the row after the header of a `--format csv` answer (the
// calibration's notes, on stderr, may come before it).
double heading_rmse_deg(const std::string& output) {
  const std::size_t header = output.find("trial,method,total_deg,heading_deg,inclination_deg");
  if (header == std::string::npos) {
    ADD_FAILURE() << "no CSV header in:\n" << output;
    return 0.0;
  }
  std::istringstream lines(output.substr(header));
  std::string row;
  std::getline(lines, row);
  std::getline(lines, row);
  EXPECT_EQ(row.substr(0, 4), "log,") << output;
  std::istringstream fields(row);
  std::string field;
  for (int i = 0; i < 4; ++i) std::getline(fields, field, ',');
  return std::stod(field);
}

TEST(AttitudeCommands, EvaluateAttitudeScoresASimulatedDiveAfterCalibration) {
  const auto dir = test::scratch_dir("cli_evaluate_attitude");
  std::string output;
  ASSERT_EQ(test::run_divenav("simulate --scenario dive --seed 1 --grade mems-good --duration 420 "
                              "--out '" +
                                  dir.string() + "'",
                              &output),
            0)
      << output;
  // The declination the simulator used (the World Magnetic Model's at its site).
  std::ifstream sensors(dir / "sensors.json");
  const double declination_deg =
      nlohmann::json::parse(sensors)["site"]["declination_deg"].get<double>();
  const std::string files = "'" + (dir / "log.csv").string() + "' '" +
                            (dir / "truth.csv").string() + "' --method smoother --format csv " +
                            "--declination " + std::to_string(declination_deg);
  std::string raw;
  std::string calibrated;
  ASSERT_EQ(test::run_divenav("evaluate-attitude " + files, &raw), 0) << raw;
  ASSERT_EQ(test::run_divenav("evaluate-attitude " + files + " --calibrate", &calibrated), 0)
      << calibrated;
  // The drawn hard iron turns the raw compass by degrees; the figure-eight fit removes it.
  EXPECT_GT(heading_rmse_deg(raw), 2.0) << raw;
  EXPECT_LT(heading_rmse_deg(calibrated), 1.0) << calibrated;
}

// --ekf changes one setting of the filter the smoother runs (what
// scripts/broad_leave_one_out.sh varies); a name that is no setting is a usage error naming them.
TEST(AttitudeCommands, EkfSettingsReachTheSmoother) {
  const auto dir = test::scratch_dir("cli_attitude_ekf_settings");
  std::string output;
  ASSERT_EQ(test::run_divenav("simulate --scenario straight --seed 3 --grade phone --duration 120 "
                              "--rate 50 --out '" +
                                  dir.string() + "'",
                              &output),
            0)
      << output;
  const std::string files = "evaluate-attitude '" + (dir / "log.csv").string() + "' '" +
                            (dir / "truth.csv").string() + "' --method smoother --format csv";
  std::string defaults;
  std::string trusting;
  ASSERT_EQ(test::run_divenav(files, &defaults), 0) << defaults;
  ASSERT_EQ(test::run_divenav(files + " --ekf mag_heading_sigma_deg=0.05", &trusting), 0)
      << trusting;
  EXPECT_GT(std::abs(heading_rmse_deg(defaults) - heading_rmse_deg(trusting)), 0.01)
      << defaults << trusting;
  EXPECT_EQ(test::run_divenav(files + " --ekf mag_sigma=1", &output), 2);
  EXPECT_NE(output.find("mag_heading_sigma_deg"), std::string::npos) << output;
  EXPECT_EQ(test::run_divenav(files + " --ekf accel_motion_mps2=fast", &output), 2);
  EXPECT_NE(output.find("'fast' is not a number"), std::string::npos) << output;
}

}  // namespace
}  // namespace divenav
