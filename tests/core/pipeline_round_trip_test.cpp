// simulate → process on every scenario, asserting on the reconstruction against the truth.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/track_error.hpp"
#include "math/rotation.hpp"
#include "pipeline/process.hpp"
#include "sim/simulator.hpp"
#include "sim/truth_io.hpp"
#include "support/simulation_settings.hpp"

namespace divenav {
namespace {

struct RoundTrip {
  Simulation sim;
  ProcessResult result;
  TrackError error;
};

RoundTrip round_trip(const std::string& scenario, const std::string& grade, Platform platform,
                     double duration_s = 0.0, double rate_hz = 100.0, std::uint64_t seed = 1) {
  RoundTrip trip{
      simulate(test::simulation_settings(scenario, grade, duration_s, rate_hz, seed)), {}, {}};
  ProcessSettings process;
  process.platform = platform;
  process.declination_deg = trip.sim.settings.field.declination_deg;  // the field simulated
  trip.result = process_log(trip.sim.log, process);
  trip.error = compare_tracks(trip.result.track, truth_track(trip.sim));
  return trip;
}

TEST(RoundTrip, IdealCircleReconstructsTheCircle) {
  // Seed §4.1 with perfect sensors and known initial state: the only error is the integration
  // scheme's. Two laps of the unit circle at 100 Hz stay within 2 cm of it.
  const RoundTrip trip = round_trip("circle", "ideal", Platform::vehicle);
  EXPECT_LT(trip.error.max_horizontal_m, 0.02);
  const Eigen::Vector3d end = trip.result.track.position_enu_m.back();
  EXPECT_NEAR(end.head<2>().norm(), 1.0, 0.02);
}

TEST(RoundTrip, StaticDeviceStaysPut) {
  const RoundTrip diver = round_trip("static", "mems-good", Platform::diver, 120.0);
  EXPECT_LT(diver.error.max_horizontal_m, 0.5);
  EXPECT_LT(diver.result.summary.kicks, 3u);
  std::size_t rest = 0;
  for (const MotionMode m : diver.result.track.mode) rest += m == MotionMode::rest;
  EXPECT_GT(static_cast<double>(rest) / diver.result.track.size(), 0.95);
}

TEST(RoundTrip, IdealStraightBoardRideByStrapdown) {
  const RoundTrip trip = round_trip("straight", "ideal", Platform::vehicle);
  EXPECT_GT(trip.error.truth_distance_m, 20.0);
  EXPECT_LT(trip.error.final_percent_of_distance, 1.0);
}

TEST(RoundTrip, IdealCorridorThereAndBack) {
  const RoundTrip trip = round_trip("corridor", "ideal", Platform::vehicle);
  EXPECT_GT(trip.error.truth_distance_m, 15.0);
  EXPECT_LT(trip.error.final_percent_of_distance, 2.0);
}

TEST(RoundTrip, DiveWithEntryAndExitFixes) {
  const RoundTrip trip = round_trip("dive", "mems-good", Platform::diver, 1500.0, 50.0, 4);
  EXPECT_GT(trip.error.truth_distance_m, 400.0);
  EXPECT_LT(trip.error.final_horizontal_m, 15.0);  // the exit fix (σ 3 m) closes the loop
  EXPECT_LT(trip.error.rms_percent_of_distance, 5.0);
  EXPECT_LT(trip.error.depth_rms_m, 0.1);
  const double true_kicks = trip.sim.truth.states.back().kick_count;
  EXPECT_NEAR(static_cast<double>(trip.result.summary.kicks), true_kicks, 0.05 * true_kicks);
  ASSERT_TRUE(trip.result.summary.final_lat_lon.has_value());
}

TEST(RoundTrip, LogWithoutMagnetometerOrPressureSaysWhatItCouldNotEstimate) {
  SimulationSettings settings;
  settings.scenario.name = "dive";
  settings.scenario.duration_s = 600.0;
  settings.rate_hz = 25.0;
  settings.with_magnetometer = false;
  settings.with_pressure = false;
  Simulation sim = simulate(settings);
  sim.log.fixes.clear();
  const ProcessResult result = process_log(sim.log, ProcessSettings{});
  const auto& missing = result.summary.not_estimated;
  const auto mentions = [&missing](const std::string& word) {
    for (const auto& line : missing) {
      if (line.find(word) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(mentions("depth"));
  EXPECT_TRUE(mentions("heading"));
  EXPECT_TRUE(mentions("geographic"));
  EXPECT_FALSE(result.summary.final_lat_lon.has_value());
  EXPECT_TRUE(std::isnan(result.track.depth_m[100]));
  EXPECT_TRUE(std::isnan(result.summary.max_depth_m));
  EXPECT_NE(summary_json(result.summary).find("\"max_depth_m\": null"), std::string::npos);
}

}  // namespace
}  // namespace divenav
