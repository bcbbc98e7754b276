// Are the track's 95 % ellipses honest? Over several simulated dives (entry and exit fixes, the
// pipeline's defaults), the fraction of rows whose true position lies inside the ellipse should
// be near 95 %: issue 10 asks 0.90–0.98. Below, the ellipses are overconfident; above, they are
// so wide that they tell the diver little.
//
// Disabled while the present uncertainty model is conservative (99.3–100 % in
// docs/benchmarks.md; issue 15 revises the model): run it with
//   ./build/tests/divenav_tests --gtest_also_run_disabled_tests --gtest_filter='EllipseCoverage*'
// and enable it when it passes. The band is the issue's; it is not to be widened to pass.
#include <gtest/gtest.h>

#include "eval/track_error.hpp"
#include "pipeline/process.hpp"
#include "sim/simulator.hpp"
#include "sim/truth_io.hpp"

namespace divenav {
namespace {

TEST(EllipseCoverage, DISABLED_NinetyFivePercentEllipsesCoverTruthOnNinetyToNinetyEightPercent) {
  double inside_rows = 0.0;
  double rows = 0.0;
  for (const std::uint64_t seed : {11, 12, 13, 14, 15, 16}) {
    SimulationSettings simulation;
    simulation.scenario.name = "dive";
    simulation.scenario.seed = seed;
    simulation.scenario.duration_s = 1200.0;
    simulation.grade = seed % 2 ? "phone" : "mems-good";
    simulation.rate_hz = 25.0;
    const Simulation sim = simulate(simulation);
    ProcessSettings settings;
    settings.declination_deg = simulation.field.declination_deg;
    const ProcessResult result = process_log(sim.log, settings);
    const TrackError error = compare_tracks(result.track, truth_track(sim));
    inside_rows += error.coverage_95 * static_cast<double>(error.rows);
    rows += static_cast<double>(error.rows);
  }
  const double coverage = inside_rows / rows;
  EXPECT_GE(coverage, 0.90);
  EXPECT_LE(coverage, 0.98);
}

}  // namespace
}  // namespace divenav
