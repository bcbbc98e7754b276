// Are the track's 95 % ellipses honest? Over several simulated dives (entry and exit fixes, the
// pipeline's defaults), the fraction of rows whose true position lies inside the ellipse should
// be near 95 %: issue 10 asks 0.90–0.98, issue 15 0.85–0.99 in field conditions. Below, the
// ellipses are overconfident; above, they are so wide that they tell the diver little. The lower
// bounds are the issues'; the upper side is tested by the median d² (below), not by coverage.
//
// The noise model was fitted on seeds 1–16 (docs/position.md, "Calibration"); docs/benchmarks-
// field.md reports seeds 3001+. These tests use seeds 101–106, in neither. Rows of one dive are
// nearly all inside or all outside (the error is a few numbers per dive: the current's change,
// the stride), so each test pools six 40-minute dives, phone and good-MEMS grades alternating;
// 12.5 Hz keeps the kicks (≤ 1.2 Hz) and the test short (about 0.5 s of CPU per dive in Release).
#include <gtest/gtest.h>

#include <random>

#include "eval/track_error.hpp"
#include "pipeline/process.hpp"
#include "sim/field_conditions.hpp"
#include "sim/simulator.hpp"
#include "sim/truth_io.hpp"

namespace divenav {
namespace {

// A family changes its stride and current over the whole dive whatever its length, so its
// dives are of the length it was drawn for (40 minutes).
constexpr double kDuration_s = 2400.0;
constexpr std::uint64_t kFirstSeed = 101;
constexpr int kDives = 6;

struct Coverage {
  double fraction = 0.0;            // of all rows
  double median_distance_sq = 0.0;  // median over dives of their median (χ²(2): 1.39)
};

// Row coverage over dives of `family` with its own current (a turning, growing one for varying
// and field); `steady_current_mps` > 0 gives the family's dives that steady current instead, in
// a direction drawn per seed.
Coverage coverage_over_dives(const std::string& family, double steady_current_mps = 0.0) {
  double inside_rows = 0.0;
  double rows = 0.0;
  std::vector<double> medians;
  for (std::uint64_t seed = kFirstSeed; seed < kFirstSeed + kDives; ++seed) {
    SimulationSettings simulation;
    simulation.scenario.name = "dive";
    simulation.scenario.seed = seed;
    simulation.scenario.duration_s = kDuration_s;
    apply_model_family(simulation.scenario, family);
    if (steady_current_mps > 0.0) {
      std::mt19937_64 random(seed);
      const double direction = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(random);
      simulation.scenario.current_en_mps =
          steady_current_mps * Eigen::Vector2d(std::sin(direction), std::cos(direction));
    }
    simulation.grade = seed % 2 ? "phone" : "mems-good";
    simulation.rate_hz = 12.5;
    const Simulation sim = simulate(simulation);
    ProcessSettings settings;
    settings.declination_deg = simulation.field.declination_deg;
    const ProcessResult result = process_log(sim.log, settings);
    const TrackError error = compare_tracks(result.track, truth_track(sim));
    inside_rows += error.coverage_95 * static_cast<double>(error.rows);
    rows += static_cast<double>(error.rows);
    medians.push_back(error.median_mahalanobis_sq);
  }
  std::sort(medians.begin(), medians.end());
  return {inside_rows / rows, 0.5 * (medians[kDives / 2 - 1] + medians[kDives / 2])};
}

// Coverage alone cannot show ellipses too wide when the errors are light-tailed: a family's
// current turns and grows at a rate drawn from a bounded range, so its position error is a
// smooth hump of bounded size, and the 95 % ellipse of the right σ holds nearly all of it (on
// seeds 101–106: median d² 1.6–1.8, RMS of error/σ 0.95–1.07 along and across the track, coverage
// 0.997–1.000). So the "too wide" side is the median squared Mahalanobis distance, which for
// honest ellipses is the χ²(2) median, 1.39: within a factor 2 of it (σ within √2), and the
// "too narrow" side is the issues' lower coverage bound.
constexpr double kHonestMedianSq = 1.386;

// Field conditions (askew mounting, a stride changing over the dive, a current that turns and
// grows, gaps, an anomaly): before issue 15's mounting state and random walks the ellipses
// covered 0.14–0.30 of rows; on the development seeds 0.94 (median d² 2.0).
TEST(EllipseCoverage, FieldConditionsEllipsesCoverTruthAndAreNotTooWide) {
  const Coverage coverage = coverage_over_dives("field");
  EXPECT_GE(coverage.fraction, 0.85);
  EXPECT_GE(coverage.median_distance_sq, 0.5 * kHonestMedianSq);
  EXPECT_LE(coverage.median_distance_sq, 2.0 * kHonestMedianSq);
}

// A current that turns and grows through the dive, as at a tidal site near slack water (family
// varying: standard motion, the stride and current changing): the case the current's random
// walk is sized for (development seeds: coverage 0.955, median d² 1.6).
TEST(EllipseCoverage, ChangingCurrentEllipsesCoverTruthAndAreNotTooWide) {
  const Coverage coverage = coverage_over_dives("varying");
  EXPECT_GE(coverage.fraction, 0.90);
  EXPECT_GE(coverage.median_distance_sq, 0.5 * kHonestMedianSq);
  EXPECT_LE(coverage.median_distance_sq, 2.0 * kHonestMedianSq);
}

// A steady current (standard dives, 0.15 m/s): entry and exit fixes cannot tell it from one that
// changed by the 0.1 m/s the walk allows in 40 minutes, so here the ellipses are wider than the
// errors (development seeds: coverage 1.00, median d² 0.15–0.24; docs/position.md). What must
// hold is that they are not overconfident, and not wider than that walk explains.
TEST(EllipseCoverage, SteadyCurrentEllipsesAreNotOverconfident) {
  const Coverage coverage = coverage_over_dives("standard", 0.15);
  EXPECT_GE(coverage.fraction, 0.95);
  EXPECT_GE(coverage.median_distance_sq, 0.05);
  EXPECT_LE(coverage.median_distance_sq, 2.0 * kHonestMedianSq);
}

}  // namespace
}  // namespace divenav
