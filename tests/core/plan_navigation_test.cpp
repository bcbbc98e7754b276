// Compass legs with a current (the ferry angle) and the 95 % error ellipses, against the issue's
// worked example, closed forms and a Monte Carlo of the same model.
#include <gtest/gtest.h>

#include <cmath>

#include "plan/navigation_error_budget.hpp"
#include "plan/navigation_leg.hpp"

namespace divenav {
namespace {

TEST(PlanNavigation, IssueExampleFerryAngle) {
  // 100 m on 000°, 0.40 m/s, current 0.10 m/s towards 090°, 1.0 m per kick.
  const LegSolution s = solve_leg({0.0, 100.0, 18.0}, 0.40, {0.10, 90.0}, 1.0, {0.0, 0.0});
  EXPECT_NEAR(s.steer_deg, 345.5, 0.05);
  EXPECT_NEAR(s.time_s, 258.0, 0.5);
  EXPECT_EQ(std::lround(s.kicks), 103);
  EXPECT_NEAR(s.ground_mps, 0.4 * std::sqrt(1.0 - 0.0625), 1e-12);
  EXPECT_NEAR(s.reciprocal_deg, 165.5, 0.05);
  // Back on 180° the same current (to the diver's left now) is met by steering right of 180°.
  EXPECT_NEAR(s.return_steer_deg, 180.0 + 14.4775, 1e-3);
  EXPECT_NEAR(s.end_en_m.y(), 100.0, 1e-9);
}

TEST(PlanNavigation, SingleLegWithoutCurrentIsTheCourse) {
  const LegSolution s = solve_leg({73.0, 250.0, 10.0}, 0.5, {0.0, 0.0}, 0.8, {1.0, 2.0});
  EXPECT_DOUBLE_EQ(s.steer_deg, 73.0);
  EXPECT_DOUBLE_EQ(s.reciprocal_deg, 253.0);
  EXPECT_DOUBLE_EQ(s.return_steer_deg, 253.0);
  EXPECT_DOUBLE_EQ(s.time_s, 500.0);
  EXPECT_DOUBLE_EQ(s.kicks, 312.5);
  EXPECT_NEAR(s.end_en_m.x(), 1.0 + 250.0 * std::sin(73.0 * M_PI / 180.0), 1e-9);
}

TEST(PlanNavigation, HeadOnCurrentSlowsWithoutTurning) {
  const LegSolution s = solve_leg({90.0, 100.0, 10.0}, 0.5, {0.2, 270.0}, 1.0, {0.0, 0.0});
  EXPECT_NEAR(s.steer_deg, 90.0, 1e-9);
  EXPECT_NEAR(s.time_s, 100.0 / 0.3, 1e-9);
  EXPECT_THROW((void)solve_leg({90.0, 100.0, 10.0}, 0.5, {0.6, 0.0}, 1.0, {0.0, 0.0}),
               std::invalid_argument);  // cross current faster than the swimmer
  EXPECT_THROW((void)solve_leg({90.0, 100.0, 10.0}, 0.5, {0.6, 270.0}, 1.0, {0.0, 0.0}),
               std::invalid_argument);  // head current faster than the swimmer
}

std::vector<LegSolution> square(double side_m, const WaterCurrent& current) {
  std::vector<LegSolution> legs;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  for (const double course : {0.0, 90.0, 180.0, 270.0}) {
    legs.push_back(solve_leg({course, side_m, 12.0}, 0.4, current, 1.0, at));
    at = legs.back().end_en_m;
  }
  return legs;
}

TEST(PlanNavigation, SquareClosesWithAndWithoutCurrent) {
  for (const WaterCurrent current : {WaterCurrent{0.0, 0.0}, WaterCurrent{0.15, 40.0}}) {
    const auto legs = square(80.0, current);
    EXPECT_NEAR(legs.back().end_en_m.norm(), 0.0, 1e-9);
    // And the dead-reckoned water track plus the current's drift lands on each turn point.
    Eigen::Vector2d at = Eigen::Vector2d::Zero();
    for (const auto& l : legs) {
      at += 0.4 * l.time_s * heading_vector(l.steer_deg) + current.velocity_en_mps() * l.time_s;
      EXPECT_NEAR((at - l.end_en_m).norm(), 0.0, 1e-9);
    }
  }
}

TEST(PlanNavigation, EllipseOfOneLegIsTheSmallAngleClosedForm) {
  // One leg, small steering error only: cross-track σ = L σψ, along-track σ ≈ L σψ²/√2 ≈ 0.
  const LegSolution leg = solve_leg({0.0, 200.0, 10.0}, 0.5, {0.0, 0.0}, 1.0, {0.0, 0.0});
  NavUncertainty u;
  u.heading_leg_deg = 1.0;
  const auto e = turn_point_ellipses({leg}, 0.5, u).front();
  const double sigma = 200.0 * 1.0 * M_PI / 180.0;
  EXPECT_NEAR(e.ellipse95.semi_major_m,
              std::sqrt(5.991464547) * sigma * std::exp(-0.5 * std::pow(M_PI / 180.0, 2)) *
                  std::sqrt(std::sinh(std::pow(M_PI / 180.0, 2)) / std::pow(M_PI / 180.0, 2)),
              1e-6);
  EXPECT_NEAR(e.ellipse95.major_axis_heading_deg, 90.0, 1e-6);  // across a northbound leg
  // A stride spread alone stretches along the leg: σ = L σε.
  NavUncertainty stride;
  stride.stride_relative = 0.05;
  const auto s = turn_point_ellipses({leg}, 0.5, stride).front();
  EXPECT_NEAR(s.ellipse95.semi_major_m, std::sqrt(5.991464547) * 200.0 * 0.05, 1e-6);
  EXPECT_NEAR(std::fmod(s.ellipse95.major_axis_heading_deg, 180.0), 0.0, 1e-6);
  // A current error alone: a circle of σ t.
  NavUncertainty current;
  current.current_mps = 0.02;
  const auto c = turn_point_ellipses({leg}, 0.5, current).front();
  EXPECT_NEAR(c.ellipse95.semi_major_m, std::sqrt(5.991464547) * 0.02 * 400.0, 1e-6);
  EXPECT_NEAR(c.ellipse95.semi_minor_m, c.ellipse95.semi_major_m, 1e-6);
}

TEST(PlanNavigation, CompassBiasOnASquareIsARotationOfTheWholeRoute) {
  // A common heading error rotates the track about the start: the closed square stays closed
  // (mean and spread of the end point ≈ 0), the far corners move most.
  NavUncertainty u;
  u.heading_bias_deg = 5.0;
  const auto e = turn_point_ellipses(square(100.0, {0.0, 0.0}), 0.4, u);
  EXPECT_LT(e.back().ellipse95.semi_major_m, 1e-6);
  EXPECT_GT(e[1].ellipse95.semi_major_m, e[0].ellipse95.semi_major_m);
  EXPECT_NEAR(e[1].ellipse95.semi_major_m,
              std::sqrt(5.991464547) * std::sqrt(2.0) * 100.0 * 5.0 * M_PI / 180.0, 0.5);
}

TEST(PlanNavigation, ErrorBudgetAgreesWithMonteCarloWithin5Percent) {
  const auto legs = square(120.0, {0.1, 60.0});
  NavUncertainty u;
  u.heading_bias_deg = 4.0;
  u.heading_leg_deg = 6.0;
  u.stride_relative = 0.06;
  u.current_mps = 0.03;
  const auto closed = turn_point_ellipses(legs, 0.4, u);
  const auto mc = turn_point_ellipses_monte_carlo(legs, 0.4, u, 40000, 7);
  ASSERT_EQ(closed.size(), mc.size());
  for (std::size_t k = 0; k < closed.size(); ++k) {
    EXPECT_NEAR(mc[k].ellipse95.semi_major_m / closed[k].ellipse95.semi_major_m, 1.0, 0.05)
        << "turn point " << k;
    EXPECT_NEAR(mc[k].ellipse95.semi_minor_m / closed[k].ellipse95.semi_minor_m, 1.0, 0.05)
        << "turn point " << k;
    EXPECT_NEAR((mc[k].mean_offset_en_m - closed[k].mean_offset_en_m).norm(), 0.0,
                0.05 * closed[k].ellipse95.semi_major_m);
  }
}

TEST(PlanNavigation, LargeHeadingErrorsStayExactAgainstMonteCarlo) {
  // 25° per leg is far outside small angles: the exact Gaussian identities still hold.
  const auto legs = square(100.0, {0.0, 0.0});
  NavUncertainty u;
  u.heading_leg_deg = 25.0;
  const auto closed = turn_point_ellipses(legs, 0.4, u);
  const auto mc = turn_point_ellipses_monte_carlo(legs, 0.4, u, 40000, 11);
  for (std::size_t k = 0; k < closed.size(); ++k) {
    EXPECT_NEAR(mc[k].ellipse95.semi_major_m / closed[k].ellipse95.semi_major_m, 1.0, 0.05) << k;
    EXPECT_NEAR(mc[k].ellipse95.semi_minor_m / closed[k].ellipse95.semi_minor_m, 1.0, 0.05) << k;
  }
}

}  // namespace
}  // namespace divenav
