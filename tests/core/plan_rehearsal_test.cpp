// The planner's rehearsal of docs/examples/plan_square.json: 0.4 m/s at 0.9 m per kick is a
// cadence of 0.44 Hz, below the seed's 0.5 Hz band edge. With that edge the kick detector missed
// most of these kicks and the reconstruction drifted 33-132 m from the truth (issue 13's
// weakness); the kick band now starts at 0.22 Hz (mode_features.hpp).
#include <gtest/gtest.h>

#include <algorithm>

#include "eval/mode_evaluation.hpp"
#include "io/file_text.hpp"
#include "plan/plan_file.hpp"
#include "plan/plan_outcome.hpp"
#include "plan/plan_rehearsal.hpp"

namespace divenav {
namespace {

const std::string kSquarePlan =
    std::string(DIVENAV_TEST_DATA) + "/../../docs/examples/plan_square.json";

// The truth state nearest in time to each track row.
std::vector<MotionMode> truth_modes_at(const Simulation& sim, const std::vector<double>& t_s) {
  std::vector<double> truth_t;
  for (const TruthState& s : sim.truth.states) truth_t.push_back(s.t_s);
  std::vector<MotionMode> modes;
  for (const double t : t_s) {
    const auto it = std::lower_bound(truth_t.begin(), truth_t.end(), t);
    const std::size_t i = std::min<std::size_t>(it - truth_t.begin(), truth_t.size() - 1);
    modes.push_back(sim.truth.states[i].mode);
  }
  return modes;
}

TEST(PlanRehearsal, TheSquarePlansSlowKicksAreCountedAndTheReconstructionFollowsTheTruth) {
  const DivePlan plan = parse_dive_plan(read_file_text(kSquarePlan), kSquarePlan);
  const PlanOutcome outcome = evaluate_plan(plan, {});
  ASSERT_NEAR(plan.route->swim_mps / outcome.stride_m, 0.444, 0.001);  // the cadence, Hz
  const Rehearsal r = rehearse_plan(plan, outcome, {});
  const Simulation& sim = r.simulation;
  const ModeDetection& modes = r.reconstruction.modes;  // its kick cycles; per-row modes: the track
  const long truth_kicks = sim.truth.states.back().kick_count - sim.truth.states.front().kick_count;
  const ModeScore score =
      score_modes(truth_modes_at(sim, r.reconstruction.track.t_s), r.reconstruction.track.mode,
                  truth_kicks, static_cast<long>(modes.kicks.size()));
  // The legs are kicked at the planned cadence for their planned time, nothing else is.
  double planned_kicks = 0.0;
  for (const LegSolution& leg : outcome.legs) planned_kicks += leg.time_s * 0.4 / 0.9;
  EXPECT_NEAR(static_cast<double>(truth_kicks), planned_kicks, 5.0);
  EXPECT_LT(score.kick_count_error(), 0.02) << format_mode_score(score);
  EXPECT_GT(score.recall(MotionMode::kick), 0.97) << format_mode_score(score);
  EXPECT_GT(score.accuracy(), 0.95) << format_mode_score(score);
  ASSERT_EQ(r.legs.size(), 4u);
  for (const LegRehearsal& leg : r.legs) {
    // The true diver follows the plan within the turns' and speed ramps' few metres.
    EXPECT_LT((leg.true_en_m - leg.planned_en_m).norm(), 6.0);
    // The reconstruction (entry and exit fixes, the stride given) stays within 2 % of the
    // 400 m route of the truth at every turn point; with the 0.5 Hz edge it was 33-132 m off.
    EXPECT_LT((leg.reconstructed_en_m - leg.true_en_m).norm(), 8.0);
  }
}

}  // namespace
}  // namespace divenav
