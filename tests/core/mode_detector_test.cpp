#include "modes/mode_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "eval/mode_evaluation.hpp"
#include "eval/simulated_mode_score.hpp"
#include "math/rotation.hpp"
#include "sim/field_conditions.hpp"
#include "support/simulation_settings.hpp"
#include "support/synthetic_imu.hpp"

namespace divenav {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Rest, then fin kicks at `cadence_hz` (the body pitches by ±4° and surges by ±3.5 cm each
// cycle), then rest again.
SensorLog kicking_log(double cadence_hz, double kick_s) {
  test::SyntheticErrors errors;
  errors.accel_noise_mps2 = 0.02;
  errors.gyro_noise_radps = 0.002;
  test::SyntheticImu imu(50.0, errors, 4, false);
  imu.hold(20.0);
  const double omega = kTwoPi * cadence_hz;
  const double start_s = imu.time_s();
  while (imu.time_s() < start_s + kick_s) {
    const double phase = omega * (imu.time_s() - start_s);
    const double pitch_rad = deg_to_rad(4.0) * std::sin(phase);
    imu.set_attitude(attitude_from_heading_pitch_roll(30.0, rad_to_deg(pitch_rad), 0.0));
    const double surge_mps2 = -0.035 * omega * omega * std::sin(phase);
    const Eigen::Vector3d forward(std::sin(deg_to_rad(30.0)), std::cos(deg_to_rad(30.0)), 0.0);
    imu.step(surge_mps2 * forward, {0.0, -deg_to_rad(4.0) * omega * std::cos(phase), 0.0});
  }
  imu.set_attitude(attitude_from_heading_pitch_roll(30.0, 0.0, 0.0));
  imu.hold(20.0);
  return imu.log();
}

MotionMode mode_at(const SensorLog& log, const ModeDetection& d, double t_s) {
  const auto row = static_cast<std::size_t>(std::lower_bound(log.t_s.begin(), log.t_s.end(), t_s) -
                                            log.t_s.begin());
  return d.mode_per_row[row];
}

TEST(ModeDetector, RestKickRestWithCycles) {
  const SensorLog log = kicking_log(0.8, 40.0);
  const ModeDetection d = detect_motion_modes(log);
  ASSERT_EQ(d.mode_per_row.size(), log.size());
  for (double t = 0.0; t < 18.5; t += 0.5) EXPECT_EQ(mode_at(log, d, t), MotionMode::rest) << t;
  for (double t = 21.5; t < 58.5; t += 0.5) EXPECT_EQ(mode_at(log, d, t), MotionMode::kick) << t;
  // After the last kick a coast or a stop: never kick, never unknown.
  for (double t = 61.5; t < 79.5; t += 0.5) {
    EXPECT_NE(mode_at(log, d, t), MotionMode::kick) << t;
    EXPECT_NE(mode_at(log, d, t), MotionMode::unknown) << t;
  }
  // 40 s at 0.8 Hz: 32 cycles; the cycle cut by each abrupt mode edge may be lost.
  EXPECT_LE(d.kicks.size(), 32u);
  EXPECT_GE(d.kicks.size(), 30u);
  for (std::size_t k = 0; k + 1 < d.kicks.size(); ++k) {
    EXPECT_NEAR(d.kicks[k].cadence_hz, 0.8, 0.03) << k;
    // Along x the surge (0.035 omega^2 = 0.88 m/s^2) and the pitched gravity (g sin 4° = 0.68)
    // are in antiphase: 0.20 m/s^2 remain.
    EXPECT_NEAR(d.kicks[k].amplitude_mps2, 0.20, 0.03) << k;
    EXPECT_GT(d.kicks[k + 1].t_s, d.kicks[k].t_s);
  }
}

// Divers kick at 0.3-1.5 Hz. The seed's band edge (0.5 Hz, 6.7 s filters) passed a 0.35 Hz kick
// at 1 % of its power: such a diver was at rest.
TEST(ModeDetector, SlowAndFastKicksAreCountedWithTheirCadence) {
  for (const double cadence_hz : {0.3, 0.35, 1.5}) {
    const double kick_s = 60.0;
    const SensorLog log = kicking_log(cadence_hz, kick_s);
    const ModeDetection d = detect_motion_modes(log);
    for (double t = 0.0; t < 18.5; t += 0.5) {
      EXPECT_EQ(mode_at(log, d, t), MotionMode::rest) << cadence_hz << " Hz, " << t;
    }
    // One cycle's length inside each edge of the kicking.
    for (double t = 20.0 + 1.0 / cadence_hz; t < 80.0 - 1.0 / cadence_hz; t += 0.5) {
      EXPECT_EQ(mode_at(log, d, t), MotionMode::kick) << cadence_hz << " Hz, " << t;
    }
    const double cycles = cadence_hz * kick_s;  // 18, 21, 90
    EXPECT_LE(static_cast<double>(d.kicks.size()), cycles + 0.5) << cadence_hz;
    EXPECT_GE(static_cast<double>(d.kicks.size()), cycles - 2.5) << cadence_hz;
    // The cycles cut by the edges aside.
    for (std::size_t k = 1; k + 2 < d.kicks.size(); ++k) {
      EXPECT_NEAR(d.kicks[k].cadence_hz, cadence_hz, 0.03 * cadence_hz) << cadence_hz << " " << k;
    }
  }
}

TEST(ModeDetector, RowsWithoutImuHoldTheNeighboursMode) {
  SensorLog log = kicking_log(1.0, 30.0);
  const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::nan(""));
  for (std::size_t row = 3; row < log.size(); row += 4) {
    log.accel_mps2[row] = nan;  // e.g. pressure-only rows of a multi-rate log
    log.gyro_radps[row] = nan;
  }
  const ModeDetection d = detect_motion_modes(log);
  ASSERT_EQ(d.mode_per_row.size(), log.size());
  for (std::size_t row = 3; row < log.size(); row += 4) {
    EXPECT_EQ(d.mode_per_row[row], d.mode_per_row[row - 1]) << row;
  }
  EXPECT_LE(d.kicks.size(), 30u);  // 30 s at 1 Hz
  EXPECT_GE(d.kicks.size(), 28u);
}

TEST(ModeDetector, TooShortALogIsUnknown) {
  test::SyntheticImu imu(50.0, {}, 5, false);
  imu.hold(0.1);
  const ModeDetection d = detect_motion_modes(imu.log());
  ASSERT_EQ(d.mode_per_row.size(), imu.log().size());
  for (const MotionMode m : d.mode_per_row) EXPECT_EQ(m, MotionMode::unknown);
  EXPECT_TRUE(d.kicks.empty());
}

ModeScore score_simulation(const std::string& scenario, const std::string& grade,
                           std::uint64_t seed, double duration_s) {
  SimulationSettings settings;
  settings.scenario.name = scenario;
  settings.scenario.seed = seed;
  settings.scenario.duration_s = duration_s;
  settings.grade = grade;
  return score_simulated_modes(settings);
}

// The full figures over many seeds are in docs/benchmarks-signal.md (divenav modes-benchmark);
// here one held-out seed of each scenario guards them.
TEST(ModeDetector, SimulatedDive) {
  const ModeScore score = score_simulation("dive", "phone", 201, 420.0);
  EXPECT_GT(score.accuracy(), 0.95);
  EXPECT_LT(score.kick_count_error(), 0.03);
  EXPECT_GT(score.recall(MotionMode::unknown), 0.9);  // the surface figure-eight
  // The 36 s kick band rings for ~2 s around the figure-eight's strong motion: those 2 s of the
  // 20 s on the boat read as unknown (0.018 of the rest rows).
  EXPECT_GT(score.recall(MotionMode::rest), 0.88);
}

// Another technique, held out of the detector's first design: kicks in bursts of 3-6 with 2-5 s
// glides between them. Before the pauses inside kick runs were looked for, half of these glides
// read as kicks (docs/benchmarks.md, "Motion modes").
TEST(ModeDetector, KickAndGlideBursts) {
  SimulationSettings settings = test::simulation_settings("dive", "phone", 600.0, 100.0, 207);
  apply_model_family(settings.scenario, "kick-glide");
  const ModeScore score = score_simulated_modes(settings);
  EXPECT_GT(score.accuracy(), 0.86);
  EXPECT_GT(score.recall(MotionMode::glide), 0.65);
  EXPECT_LT(score.kick_count_error(), 0.08);
}

// A slow diver (the slow-kick family: the standard dive's cadences times 0.6-0.7, 0.3-0.84 Hz;
// descent 0.36-0.42 Hz, ascent 0.30-0.35 Hz), held out of the band's design: kicks counted and
// modes found as on the standard family.
TEST(ModeDetector, SlowKickFamilyDive) {
  SimulationSettings settings = test::simulation_settings("dive", "phone", 900.0, 100.0, 211);
  apply_model_family(settings.scenario, "slow-kick");
  const ModeScore score = score_simulated_modes(settings);
  EXPECT_GT(score.accuracy(), 0.95) << format_mode_score(score);
  EXPECT_GT(score.recall(MotionMode::kick), 0.97) << format_mode_score(score);
  EXPECT_LT(score.kick_count_error(), 0.03) << format_mode_score(score);
}

// A diver who stops after kicking brakes within a second; one who coasts slows for seconds.
// The phone's forward acceleration carries a few hundredths of a m/s² of bias, as much as the
// glide probe's threshold: without the probe's shape test (glide_shape_ratio 0) this dive's
// stops read as 15 s coasts, 3.8 % of its rest rows (docs/benchmarks.md, "the rest → glide
// regression").
TEST(ModeDetector, AStopAfterKickingIsRestNotACoast) {
  const SimulationSettings settings = test::simulation_settings("dive", "phone", 0.0, 100.0, 213);
  const ModeScore score = score_simulated_modes(settings);
  const auto rest = static_cast<std::size_t>(MotionMode::rest);
  const auto glide = static_cast<std::size_t>(MotionMode::glide);
  const double rest_rows = static_cast<double>(
      std::accumulate(score.counts[rest].begin(), score.counts[rest].end(), std::size_t{0}));
  EXPECT_LT(static_cast<double>(score.counts[rest][glide]) / rest_rows, 0.02)
      << format_mode_score(score);
  EXPECT_GT(score.recall(MotionMode::glide), 0.6) << format_mode_score(score);
}

// The 36 s kick band rings for about 2 s around the surface figure-eight; the flicker of kick it
// leaves is merged away, and must not leave a coast behind (it did: 9 s of glide on this dive).
TEST(ModeDetector, NoCoastAfterTheSurfaceCalibration) {
  const SimulatedModeLog run =
      simulate_mode_log(test::simulation_settings("dive", "phone", 0.0, 100.0, 301));
  const ModeDetection d = detect_motion_modes(run.log);
  const auto& truth = run.truth_per_row;
  std::size_t row = 0;
  while (row < truth.size() && truth[row] != MotionMode::unknown) ++row;
  while (row < truth.size() && truth[row] == MotionMode::unknown) ++row;
  std::size_t rest_rows = 0;
  for (; row < truth.size() && truth[row] == MotionMode::rest; ++row, ++rest_rows) {
    ASSERT_NE(d.mode_per_row[row], MotionMode::glide) << "t = " << run.log.t_s[row] << " s";
  }
  EXPECT_GT(rest_rows, 500u);  // the dive waits on the surface before it descends
}

TEST(ModeDetector, SimulatedBoardRides) {
  const ModeScore straight = score_simulation("straight", "mems-good", 202, 0.0);
  EXPECT_GT(straight.accuracy(), 0.93);
  EXPECT_EQ(straight.detected_kicks, straight.truth_kicks);
  const ModeScore corridor = score_simulation("corridor", "phone", 203, 0.0);
  EXPECT_GT(corridor.accuracy(), 0.90);
  EXPECT_EQ(corridor.detected_kicks, corridor.truth_kicks);
  EXPECT_GT(corridor.recall(MotionMode::glide), 0.9);
}

TEST(ModeEvaluation, CountsAndFormats) {
  using M = MotionMode;
  const ModeScore s = score_modes({M::rest, M::rest, M::kick, M::glide},
                                  {M::rest, M::kick, M::kick, M::rest}, 10, 9);
  EXPECT_DOUBLE_EQ(s.accuracy(), 0.5);
  EXPECT_DOUBLE_EQ(s.recall(M::rest), 0.5);
  EXPECT_DOUBLE_EQ(s.recall(M::glide), 0.0);
  EXPECT_TRUE(std::isnan(s.recall(M::unknown)));
  EXPECT_DOUBLE_EQ(s.kick_count_error(), 0.1);
  const std::string table = format_mode_score(s);
  EXPECT_NE(table.find("| rest | 0.0% | 50.0% | 50.0% | 0.0% | 2 |"), std::string::npos) << table;
  EXPECT_NE(table.find("sample accuracy: 50.00%"), std::string::npos) << table;
  EXPECT_THROW((void)score_modes({M::rest}, {}, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace divenav
