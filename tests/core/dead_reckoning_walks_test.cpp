// Stride and current as random walks, and the innovation check at fixes (issue 15): the fixes
// move the stride when they can tell it, a stride that changes along the dive is followed
// between fixes, and a fix the model did not expect widens the uncertainty with a warning
// instead of being trusted silently. Truth is the filter's own motion model, exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "position/diver_dead_reckoning.hpp"

namespace divenav {
namespace {

// Due east at 1 stride per second for `duration_s`, at 10 Hz; the true position of each row
// with the stride `stride_at(t)` and no current.
template <typename Stride>
DeadReckoningInput east_swim(double duration_s, Stride stride_at,
                             std::vector<Eigen::Vector2d>& truth) {
  DeadReckoningInput input;
  truth = {Eigen::Vector2d::Zero()};
  for (int i = 0; i <= static_cast<int>(duration_s * 10.0); ++i) {
    const double t = 0.1 * i;
    input.t_s.push_back(t);
    input.heading_deg.push_back(90.0);
    input.speed_per_stride.push_back(1.0);
    input.heading_sigma_deg.push_back(0.5);
    if (i > 0) truth.push_back(truth.back() + Eigen::Vector2d(0.1 * stride_at(t), 0.0));
  }
  return input;
}

DeadReckoningSettings known_current() {
  DeadReckoningSettings settings;  // stride prior 0.85 ± 0.12 m
  settings.current_sigma_mps = 0.002;
  settings.current_walk_mps_per_rts = 0.0;
  return settings;
}

// A 1200 s swim in a straight line between two fixes, the current known: the fixes tell the
// stride (0.97 m here, 0.85 ± 0.12 m the prior) to a centimetre, and the summary's prior stays
// what it was.
TEST(DeadReckoningWalks, FixesMoveTheStrideWhenTheyCanTellIt) {
  std::vector<Eigen::Vector2d> truth;
  DeadReckoningInput input = east_swim(
      1200.0, [](double) { return 0.97; }, truth);
  input.fixes = {{0.0, truth.front(), 3.0}, {1200.0, truth.back(), 3.0}};
  const DeadReckoningResult result = reconstruct_dive(input, known_current());
  EXPECT_NEAR(result.stride_m, 0.97, 0.01);
  EXPECT_LT(result.stride_sigma_m, 0.02);
  EXPECT_LT(std::abs(result.stride_m - 0.97), 3.0 * result.stride_sigma_m);
  EXPECT_DOUBLE_EQ(result.stride_prior.value_m, 0.85);
  EXPECT_DOUBLE_EQ(result.stride_prior.sigma_m, 0.12);
  EXPECT_NEAR(result.position_en_m[6000].x(), truth[6000].x(), 5.0);
}

// A stride falling from 0.95 m to 0.83 m (−13 %, fatigue) over 2400 s, with a fix every 300 s
// (a diver surfacing, or a surface swim): the smoothed stride follows it, start and end.
TEST(DeadReckoningWalks, AChangingStrideIsFollowedBetweenFixes) {
  const auto stride_at = [](double t) { return 0.95 - 0.12 * t / 2400.0; };
  std::vector<Eigen::Vector2d> truth;
  DeadReckoningInput input = east_swim(2400.0, stride_at, truth);
  for (int k = 0; k <= 8; ++k) input.fixes.push_back({300.0 * k, truth[3000 * k], 3.0});
  const DeadReckoningResult result = reconstruct_dive(input, known_current());
  EXPECT_NEAR(result.stride_start.value_m, 0.95, 0.02);
  EXPECT_NEAR(result.stride_end.value_m, 0.83, 0.02);
  EXPECT_LT(std::abs(result.stride_end.value_m - 0.83), 3.0 * result.stride_end.sigma_m);
  // A constant stride (no walk) cannot follow it: one value for the whole dive (0.918 m
  // measured), far from the end's.
  DeadReckoningSettings constant = known_current();
  constant.stride_walk_m_per_rts = 0.0;
  const DeadReckoningResult fixed = reconstruct_dive(input, constant);
  EXPECT_GT(std::abs(fixed.stride_end.value_m - 0.83), 0.05);
  EXPECT_NEAR(fixed.stride_start.value_m, fixed.stride_end.value_m, 1e-9);
}

// An exit fix 150 m north of where a dead reckoning with tight priors puts the diver (a current
// the model ruled out): χ² far beyond the 99 % point. The fix is kept, the warning names its
// time, and the ellipses before it widen (by about the inflation's square root) instead of
// claiming the old precision for a track that was bent onto the fix.
TEST(DeadReckoningWalks, AnInconsistentFixWidensTheEllipsesWithAWarning) {
  std::vector<Eigen::Vector2d> truth;
  DeadReckoningInput input = east_swim(
      1000.0, [](double) { return 0.9; }, truth);
  DeadReckoningSettings settings = known_current();
  settings.stride_m = 0.9;
  settings.stride_sigma_m = 0.01;
  input.fixes = {{0.0, truth.front(), 3.0}, {1000.0, truth.back(), 3.0}};
  const DeadReckoningResult consistent = reconstruct_dive(input, settings);
  input.fixes.back().position_en_m += Eigen::Vector2d(0.0, 150.0);
  const DeadReckoningResult inconsistent = reconstruct_dive(input, settings);
  EXPECT_EQ(consistent.inconsistent_fixes, 0u);
  EXPECT_EQ(inconsistent.inconsistent_fixes, 1u);
  bool warned = false;
  for (const auto& w : inconsistent.warnings)
    warned |= w.find("the fix at t = 1000.0 s disagrees") != std::string::npos;
  EXPECT_TRUE(warned);
  // The fix is used: the track ends there.
  EXPECT_NEAR(inconsistent.position_en_m.back().y(), 150.0, 6.0);
  const std::size_t middle = 5000;
  EXPECT_GT(inconsistent.cov_en_m2[middle](1, 1), 20.0 * consistent.cov_en_m2[middle](1, 1));
  // The widened ellipse holds the half-way offset the fix implies (75 m north at 3σ or less).
  EXPECT_LT(std::abs(inconsistent.position_en_m[middle].y() - 75.0),
            3.0 * std::sqrt(inconsistent.cov_en_m2[middle](1, 1)));
}

}  // namespace
}  // namespace divenav
