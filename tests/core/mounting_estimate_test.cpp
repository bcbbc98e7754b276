// The device's yaw in its housing from the kicks' thrust axis (issue 15, "the device strapped
// askew"), against the simulator's drawn mounting: alone, with the truth's attitude; and through
// the whole pipeline, where it turns the dead-reckoned track.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/track_error.hpp"
#include "pipeline/position_stage.hpp"
#include "pipeline/process.hpp"
#include "position/mounting_estimate.hpp"
#include "sim/field_conditions.hpp"
#include "sim/simulator.hpp"
#include "sim/truth_io.hpp"
#include "support/simulation_settings.hpp"

namespace divenav {
namespace {

Simulation askew_dive(std::uint64_t seed, const Eigen::Vector3d& mount_ypr_deg,
                      const std::string& grade = "mems-good") {
  SimulationSettings settings = test::simulation_settings("dive", grade, 900.0, 25.0, seed);
  settings.scenario.field.mount_ypr_deg = mount_ypr_deg;
  return simulate(settings);
}

std::vector<bool> kicking_rows(const Simulation& sim) {
  std::vector<bool> kicking(sim.truth.states.size());
  for (std::size_t i = 0; i < kicking.size(); ++i)
    kicking[i] = sim.truth.states[i].mode == MotionMode::kick;
  return kicking;
}

// With the true attitude and the true kicking rows the axis is the mounting's yaw (sign: the
// device turned clockwise by +yaw sees the swim direction at −yaw), within a few tenths: with
// the mounting's pitch and roll the device's projected +x turns a little with the body's trim
// (0.40° measured at −25°).
TEST(MountingEstimate, ThrustAxisGivesTheYawWithTheTrueAttitude) {
  for (const double yaw_deg : {-25.0, 0.0, 12.0}) {
    SCOPED_TRACE("yaw " + std::to_string(yaw_deg));
    const Simulation sim = askew_dive(5, {yaw_deg, 6.0, -4.0});
    std::vector<Eigen::Quaterniond> attitude;
    for (const TruthState& s : sim.truth.states) attitude.push_back(s.device_to_enu);
    MountingSettings settings;
    settings.timing = sim.log.sample_timing();
    const auto estimate = estimate_mounting(sim.log.t_s, attitude, sim.log.accel_mps2,
                                            sim.log.gyro_radps, kicking_rows(sim), settings);
    ASSERT_TRUE(estimate.has_value());
    EXPECT_NEAR(estimate->yaw_offset_deg, -yaw_deg, 0.6);
    EXPECT_GE(estimate->chunks, 5u);
    EXPECT_GT(estimate->axis_ratio, 5.0);
    EXPECT_GE(estimate->sigma_deg, settings.floor_sigma_deg);
  }
}

// Without kicking (a diver who only hovers) there is no axis to find: no estimate, and why.
TEST(MountingEstimate, NoKickingGivesNoEstimate) {
  const Simulation sim = askew_dive(6, {20.0, 0.0, 0.0});
  std::vector<Eigen::Quaterniond> attitude;
  for (const TruthState& s : sim.truth.states) attitude.push_back(s.device_to_enu);
  std::string why;
  const auto estimate =
      estimate_mounting(sim.log.t_s, attitude, sim.log.accel_mps2, sim.log.gyro_radps,
                        std::vector<bool>(sim.log.size(), false), MountingSettings{}, &why);
  EXPECT_FALSE(estimate.has_value());
  EXPECT_NE(why.find("too little kicking"), std::string::npos) << why;
}

// Through the pipeline (the attitude filter's own attitude, the detected kicks): the summary's
// mounting is the drawn yaw within 1.5°, and the track, turned by it, is as good as a straight
// mounting's (entry and exit fixes); without the estimate a 25° yaw puts the track 40 % of the
// way off (measured 3–6 % of distance RMS before issue 15's mounting state).
TEST(MountingEstimate, PipelineTurnsTheTrackByTheEstimatedMounting) {
  const Simulation straight = askew_dive(7, Eigen::Vector3d::Zero(), "phone");
  const Simulation askew = askew_dive(7, {25.0, 8.0, -6.0}, "phone");
  ProcessSettings settings;
  settings.declination_deg = askew.settings.field.declination_deg;
  const ProcessResult straight_result = process_log(straight.log, settings);
  const ProcessResult askew_result = process_log(askew.log, settings);
  ASSERT_TRUE(askew_result.summary.mount_yaw_deg.has_value());
  EXPECT_NEAR(*askew_result.summary.mount_yaw_deg, -25.0, 1.5);
  EXPECT_NEAR(*askew_result.summary.mount_yaw_from_kicks_deg, -25.0, 1.5);
  EXPECT_LT(std::abs(*askew_result.summary.mount_yaw_deg + 25.0),
            3.0 * *askew_result.summary.mount_yaw_sigma_deg);
  ASSERT_TRUE(straight_result.summary.mount_yaw_deg.has_value());
  EXPECT_NEAR(*straight_result.summary.mount_yaw_deg, 0.0, 1.5);
  const TrackError straight_error = compare_tracks(straight_result.track, truth_track(straight));
  const TrackError askew_error = compare_tracks(askew_result.track, truth_track(askew));
  EXPECT_LT(askew_error.rms_percent_of_distance, straight_error.rms_percent_of_distance + 0.5);
}

}  // namespace
}  // namespace divenav
