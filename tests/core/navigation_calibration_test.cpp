// The calibration `divenav process` applies before estimating the orientation, and scoring the
// methods on a simulated dive after it (what `divenav evaluate-attitude --calibrate` reports).
#include "calib/navigation_calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "eval/attitude_evaluation.hpp"
#include "math/rotation.hpp"
#include "sim/simulator.hpp"

namespace divenav {
namespace {

Simulation short_dive(const std::string& grade) {
  SimulationSettings settings;
  settings.scenario.name = "dive";
  settings.scenario.seed = 1;
  settings.scenario.duration_s = 420.0;  // the shortest dive: surface figure-eight included
  settings.grade = grade;
  return simulate(settings);
}

OrientationTruth truth_of(const Simulation& sim) {
  OrientationTruth truth;
  truth.source = "simulation";
  for (const TruthState& state : sim.truth.states) {
    truth.t_s.push_back(state.t_s);
    truth.device_to_enu.push_back(state.device_to_enu);
    truth.moving.push_back(1);
    truth.lines.push_back(truth.lines.size() + 2);
  }
  return truth;
}

double smoother_heading_rmse_deg(const SensorLog& log, const Simulation& sim) {
  AttitudeSettings settings;
  settings.setup.declination_deg = sim.settings.field.declination_deg;
  settings.strapdown.timing = log.sample_timing();
  const AttitudeEvaluation evaluation =
      evaluate_attitude(log, truth_of(sim), {AttitudeMethod::smoother}, settings);
  return evaluation.scores.front().rmse.heading_deg;
}

TEST(NavigationCalibration, MakesTheSimulatedCompassUsableAndLeavesTheInputAlone) {
  const Simulation sim = short_dive("mems-good");
  const NavigationCalibration calibration = calibrate_for_navigation(sim.log);
  EXPECT_TRUE(calibration.calibration.estimated.mag_hard_iron);
  EXPECT_FALSE(calibration.mag_uncalibrated);
  EXPECT_TRUE(calibrated_copy(sim.log, calibration).meta("calibration").has_value());
  EXPECT_FALSE(sim.log.meta("calibration").has_value());
  // The drawn hard iron turns the uncorrected compass by degrees; after the figure-eight fit the
  // heading is within the mems-good grade's fraction of a degree.
  const double raw_deg = smoother_heading_rmse_deg(sim.log, sim);
  const double calibrated_deg =
      smoother_heading_rmse_deg(calibrated_copy(sim.log, calibration), sim);
  EXPECT_GT(raw_deg, 2.0);
  EXPECT_LT(calibrated_deg, 1.0);
}

TEST(NavigationCalibration, AcceptsLooserMagnetometerFitsThanADeviceProfile) {
  const CalibrationSettings strict;
  const CalibrationSettings navigation = navigation_calibration_settings();
  EXPECT_GT(navigation.mag.max_hard_iron_sigma_uT, strict.mag.max_hard_iron_sigma_uT);
  EXPECT_GT(navigation.mag.max_soft_iron_sigma, strict.mag.max_soft_iron_sigma);
}

TEST(NavigationCalibration, SampleTimingFollowsTheLogMetadata) {
  SensorLog log;
  EXPECT_EQ(log.sample_timing(), SampleTiming::interval_mean);  // the usual IMU
  log.metadata["sample_timing"] = "instantaneous";            // the simulator's
  EXPECT_EQ(log.sample_timing(), SampleTiming::instantaneous);
}

}  // namespace
}  // namespace divenav

namespace divenav {
namespace {

TEST(NavigationCalibration, CompassSigmaFollowsTheFitsStandardErrors) {
  MagQuality quality;
  quality.field_strength_uT = 50.0;
  quality.hard_iron_sigma_uT = 1.0;
  quality.soft_iron_sigma = 0.01;
  // 3 × 1 µT across a 25 µT horizontal field, and 3 × 1 % of soft iron, in quadrature.
  EXPECT_NEAR(compass_heading_sigma_deg(quality, true), rad_to_deg(std::hypot(0.12, 0.03)), 1e-9);
  // A sphere fit leaves the soft iron: 5 % of heading counted for it.
  EXPECT_NEAR(compass_heading_sigma_deg(quality, false), rad_to_deg(std::hypot(0.12, 0.05)), 1e-9);
  EXPECT_EQ(compass_heading_sigma_deg(MagQuality{}, true), 0.0);
}

TEST(NavigationCalibration, FallsBackToALastResortFitAndSaysHowUncertainItIs) {
  // Seed 1's phone figure-eight is too poorly spread for the navigation fit (dilution): with no
  // fit at all the phone's 20 µT hard iron would turn the compass by tens of degrees.
  SimulationSettings settings;
  settings.scenario.name = "dive";
  settings.scenario.seed = 1;
  settings.scenario.duration_s = 420.0;
  settings.grade = "phone";
  const Simulation sim = simulate(settings);
  EXPECT_FALSE(
      calibrate_device(sim.log, navigation_calibration_settings()).estimated.mag_hard_iron);

  const NavigationCalibration calibration = calibrate_for_navigation(sim.log);
  ASSERT_TRUE(calibration.mag_last_resort);
  EXPECT_TRUE(calibration.calibration.estimated.mag_hard_iron);
  EXPECT_FALSE(calibration.mag_uncalibrated);
  EXPECT_GT(calibration.compass_heading_sigma_deg, 1.0);
  bool noted = false;
  for (const auto& note : calibration.calibration.report.notes)
    noted |= note.find("last-resort") != std::string::npos;
  EXPECT_TRUE(noted);
  const double raw_deg = smoother_heading_rmse_deg(sim.log, sim);
  const double calibrated_deg =
      smoother_heading_rmse_deg(calibrated_copy(sim.log, calibration), sim);
  std::printf("phone seed 1: heading RMSE raw %.2f°, last-resort %.2f°, claimed compass σ %.2f°\n",
              raw_deg, calibrated_deg, calibration.compass_heading_sigma_deg);
  EXPECT_LT(calibrated_deg, raw_deg / 3.0);
  EXPECT_LT(calibrated_deg,
            2.0 * calibration.compass_heading_sigma_deg);  // the σ is not an understatement
}

}  // namespace
}  // namespace divenav
