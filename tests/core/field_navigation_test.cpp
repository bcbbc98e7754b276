// simulate → process in field conditions (issue 15): long phone dives keep an honest covariance,
// gaps in the samples are crossed and the heading recovers after them, NaN samples are survived.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "eval/track_error.hpp"
#include "math/rotation.hpp"
#include "pipeline/process.hpp"
#include "sim/field_conditions.hpp"
#include "sim/simulator.hpp"
#include "sim/truth_io.hpp"

namespace divenav {
namespace {

SimulationSettings phone_dive(std::uint64_t seed, double duration_s, double rate_hz = 50.0) {
  SimulationSettings settings;
  settings.scenario.seed = seed;
  settings.scenario.duration_s = duration_s;
  settings.grade = "phone";
  settings.rate_hz = rate_hz;
  return settings;
}

ProcessResult process_simulation(const Simulation& sim) {
  ProcessSettings process;
  process.declination_deg = sim.settings.field.declination_deg;
  return process_log(sim.log, process);
}

void expect_honest_covariances(const Track& track) {
  double largest = 0.0;
  for (std::size_t i = 0; i < track.size(); ++i) {
    const Eigen::Matrix2d& p = track.cov_en_m2[i];
    ASSERT_TRUE(p.allFinite()) << "t = " << track.t_s[i];
    ASSERT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(p).eigenvalues().minCoeff(), 0.0)
        << "t = " << track.t_s[i];
    ASSERT_TRUE(track.position_enu_m[i].allFinite()) << "t = " << track.t_s[i];
    largest = std::max(largest, p.diagonal().maxCoeff());
  }
  // The dive reached 4e17 m²; a dive between two fixes is a few hundred metres wide.
  EXPECT_LT(largest, 1e5);
}

// The "plain phone dive" of 1433 s, on several seeds: the covariance stays one.
TEST(FieldNavigation, LongPhoneDivesKeepAPositiveBoundedCovariance) {
  for (const std::uint64_t seed : {11u, 12u, 13u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Simulation sim = simulate(phone_dive(seed, 1433.0, 25.0));
    const ProcessResult result = process_simulation(sim);
    expect_honest_covariances(result.track);
  }
}

double heading_error_deg(const Track& estimate, const Simulation& sim, std::size_t row) {
  return wrap_180(estimate.heading_deg[row] - heading_deg(sim.truth.states[row].device_to_enu));
}

// A phone dropping 1.8 s of samples while the diver kicks and turns: the attitude crosses the
// gap with a widened covariance and the compass pulls the heading back (the dive went
// from −3.5° to +22°, later 70°, and never recovered).
TEST(FieldNavigation, HeadingRecoversAfterGapsInTheSamples) {
  SimulationSettings settings = phone_dive(21, 1200.0);
  for (const double start_s : {300.0, 420.0, 555.0, 700.0, 860.0})
    settings.scenario.field.dropouts.push_back({start_s, 1.8});
  const Simulation sim = simulate(settings);
  const ProcessResult result = process_simulation(sim);
  expect_honest_covariances(result.track);
  double sum2 = 0.0;
  std::size_t n = 0;
  double worst_late = 0.0;
  for (std::size_t i = 0; i < result.track.size(); ++i) {
    const double t = result.track.t_s[i];
    if (t < 300.0 || t > 1000.0 || std::isnan(result.track.heading_deg[i])) continue;
    const double e = heading_error_deg(result.track, sim, i);
    sum2 += e * e;
    ++n;
    // 20 s and more after any gap the heading is back.
    bool settled = true;
    for (const SampleDropout& d : settings.scenario.field.dropouts)
      settled &= !(t > d.start_s && t < d.start_s + 20.0);
    if (settled) worst_late = std::max(worst_late, std::abs(e));
  }
  ASSERT_GT(n, 1000u);
  EXPECT_LT(std::sqrt(sum2 / static_cast<double>(n)), 3.0);
  EXPECT_LT(worst_late, 10.0);
  bool warned = false;
  for (const auto& w : result.summary.warnings)
    warned |= w.find("gaps in the samples") != std::string::npos;
  EXPECT_TRUE(warned);
}

// NaN samples (a sensor glitch) in every IMU channel: processed as missing, the track finite.
TEST(FieldNavigation, NaNSamplesAreSurvived) {
  Simulation sim = simulate(phone_dive(31, 600.0));
  for (std::size_t i = 9000; i < sim.log.size(); i += 997) {
    sim.log.gyro_radps[i] = Eigen::Vector3d::Constant(NAN);
    sim.log.accel_mps2[i + 1] = Eigen::Vector3d::Constant(NAN);
    sim.log.mag_uT[i + 2] = Eigen::Vector3d::Constant(NAN);
  }
  const ProcessResult result = process_simulation(sim);
  expect_honest_covariances(result.track);
  const TrackError error = compare_tracks(result.track, truth_track(sim));
  EXPECT_LT(error.heading_rms_deg, 5.0);
}

}  // namespace
}  // namespace divenav

namespace divenav {
namespace {

// A wreck's anomaly of 20 µT across the horizontal field (about 19 µT here) for two minutes: a
// compass followed blindly would turn the heading by up to atan(20/19) ≈ 46°. Its strength and
// dip give it away near its peak, where the compass is skipped and the heading rides on the gyro;
// its tails (below 15 % in strength and 5° in dip) still bend the heading: measured 12.4° at
// worst (seed 41), against 46° for a compass followed blindly.
TEST(FieldNavigation, AMagneticAnomalyDoesNotTurnTheHeading) {
  SimulationSettings settings = phone_dive(41, 1200.0, 25.0);
  settings.scenario.field.anomalies.push_back({500.0, 120.0, Eigen::Vector3d(20.0, 0.0, 0.0)});
  const Simulation sim = simulate(settings);
  const ProcessResult result = process_simulation(sim);
  double worst_inside = 0.0;
  for (std::size_t i = 0; i < result.track.size(); ++i) {
    const double t = result.track.t_s[i];
    if (t > 500.0 && t < 620.0 && !std::isnan(result.track.heading_deg[i])) {
      worst_inside = std::max(worst_inside, std::abs(heading_error_deg(result.track, sim, i)));
    }
  }
  EXPECT_LT(worst_inside, 15.0);
}

}  // namespace
}  // namespace divenav
