// End-to-end run of `divenav evaluate-attitude` on a simulated dive: the CSV the figure script
// (scripts/attitude_figures.sh) reads, with and without the calibration `process` applies.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace divenav
