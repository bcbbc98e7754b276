// The dead reckoning never wrong silently (issue 15): bad rows are warned about and widen the
// ellipses, gaps are integrated across with widened uncertainty, and the covariance stays a
// covariance over long dives.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "position/diver_dead_reckoning.hpp"

namespace divenav {
namespace {

// Due east at 1 stride per second for `duration_s` at 10 Hz, without the rows in [gap_from,
// gap_to).
DeadReckoningInput straight_east(double duration_s, double gap_from_s = -1.0,
                                 double gap_to_s = -1.0) {
  DeadReckoningInput input;
  for (int i = 0; 0.1 * i <= duration_s + 1e-9; ++i) {
    const double t = 0.1 * i;
    if (t >= gap_from_s - 1e-9 && t < gap_to_s - 1e-9) continue;
    input.t_s.push_back(t);
    input.heading_deg.push_back(90.0);
    input.speed_per_stride.push_back(1.0);
  }
  return input;
}

// A stride, current and heading known exactly: only the speed noise (and gaps) remain.
DeadReckoningSettings exact_settings() {
  DeadReckoningSettings settings;
  settings.stride_m = 0.9;
  settings.stride_sigma_m = 0.0;
  settings.current_sigma_mps = 0.0;
  // Known and constant: no walks, so that a gap's added variance is the gap's alone.
  settings.stride_walk_m_per_rts = 0.0;
  settings.current_walk_mps_per_rts = 0.0;
  settings.smooth = false;
  return settings;
}

bool positive_semi_definite(const Eigen::Matrix2d& p) {
  return p.allFinite() &&
         Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(p).eigenvalues().minCoeff() >= -1e-9;
}

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const auto& w : warnings) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(DeadReckoningHealth, AGapIsCrossedAndWidensTheEllipse) {
  DeadReckoningInput gapped = straight_east(200.0, 100.0, 102.0);
  DeadReckoningInput whole = straight_east(200.0);
  // No heading bias (an empty per-row σ): the comparison isolates the gap.
  gapped.heading_sigma_deg.clear();
  whole.heading_sigma_deg.clear();
  const DeadReckoningSettings settings = exact_settings();
  const DeadReckoningResult with_gap = reconstruct_dive(gapped, settings);
  const DeadReckoningResult without = reconstruct_dive(whole, settings);
  // The diver swam on through the gap at the speed on either side: the end is where it should be.
  EXPECT_NEAR(with_gap.position_en_m.back().x(), 180.0, 1e-9);
  EXPECT_NEAR(without.position_en_m.back().x(), 180.0, 1e-9);
  // 99.9 s to 102.0 s: the unseen 2 s (beyond one step) add (0.3 m/s × 2 s)² per axis, nothing
  // else.
  const double added = with_gap.cov_en_m2.back()(0, 0) - without.cov_en_m2.back()(0, 0);
  EXPECT_NEAR(added, std::pow(settings.gap_speed_sigma_mps * 2.0, 2), 1e-3);
  EXPECT_TRUE(
      mentions(with_gap.warnings, "1 gaps in the samples (first at t = 99.90 s, longest 2.10 s)"));
  EXPECT_FALSE(mentions(without.warnings, "gaps"));
}

TEST(DeadReckoningHealth, NonFiniteRowsAreWarnedAboutAndTheTrackStaysFinite) {
  DeadReckoningInput input = straight_east(300.0);
  for (std::size_t i = 500; i < 510; ++i) input.speed_per_stride[i] = NAN;
  input.speed_per_stride[700] = INFINITY;
  input.speed_per_stride[701] = -1.0;
  for (std::size_t i = 1000; i < 1100; ++i) input.heading_deg[i] = NAN;  // +x vertical for 10 s
  input.fixes = {{0.0, {0.0, 0.0}, 3.0}};
  DeadReckoningInput clean = straight_east(300.0);
  clean.fixes = input.fixes;
  input.heading_sigma_deg.clear();  // no heading bias to blur the comparison
  clean.heading_sigma_deg.clear();
  const DeadReckoningResult result = reconstruct_dive(input, DeadReckoningSettings{});
  const DeadReckoningResult reference = reconstruct_dive(clean, DeadReckoningSettings{});
  for (std::size_t i = 0; i < result.position_en_m.size(); ++i) {
    ASSERT_TRUE(result.position_en_m[i].allFinite()) << "row " << i;
    ASSERT_TRUE(positive_semi_definite(result.cov_en_m2[i])) << "row " << i;
  }
  EXPECT_TRUE(mentions(result.warnings, "12 rows with a non-finite or negative speed"));
  EXPECT_TRUE(mentions(result.warnings, "100 moving rows without a heading"));
  // 10 s of swimming in an unknown direction: the ellipse grows across the track by about that
  // distance (0.85 m × 10 = 8.5 m; half its square per axis), not only along it.
  const double north_added = result.cov_en_m2.back()(1, 1) - reference.cov_en_m2.back()(1, 1);
  EXPECT_NEAR(north_added, 0.5 * 8.5 * 8.5, 1.0);
}

TEST(DeadReckoningHealth, TimeGoingBackwardsIsWarnedAboutNotIntegrated) {
  DeadReckoningInput input = straight_east(100.0);
  input.t_s[300] = input.t_s[299] - 0.05;  // one timestamp out of order
  input.heading_sigma_deg.clear();
  const DeadReckoningResult result = reconstruct_dive(input, exact_settings());
  EXPECT_TRUE(mentions(result.warnings, "1 steps where time goes backwards"));
  for (const auto& p : result.cov_en_m2) ASSERT_TRUE(positive_semi_definite(p));
}

}  // namespace
}  // namespace divenav
