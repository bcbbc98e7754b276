// A device route's drift corrected by fixes: exact limits (no fix, one fix), an outlier dropped,
// a scooter's re-fix jumps, and the 95 % ellipses' coverage of the truth over routes drawn from
// the model's error sources (heading bias, scale error, wandering heading, surface drift).
#include "position/route_drift.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "math/rotation.hpp"
#include "track/track.hpp"

namespace divenav {
namespace {

// 1 Hz points at 0.5 m/s for 600 s: a triangle that ends 37 m from its start (a loop), or a
// transect ending 280 m away (a drift dive, a scooter ride).
enum class Shape { loop, transect };
std::vector<Eigen::Vector2d> true_path(std::vector<double>& t_s, Shape shape = Shape::loop) {
  std::vector<Eigen::Vector2d> path;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  for (int i = 0; i <= 600; ++i) {
    t_s.push_back(i);
    path.push_back(at);
    const double course_deg = shape == Shape::transect ? (i < 200 ? 30.0 : 80.0)
                              : i < 200                ? 30.0
                              : i < 350                ? 120.0
                                                       : 230.0;
    at += 0.5 * Eigen::Vector2d(std::sin(deg_to_rad(course_deg)), std::cos(deg_to_rad(course_deg)));
  }
  return path;
}

// What a device with these errors would log for `truth` (the model of route_drift.hpp, inverted).
std::vector<Eigen::Vector2d> device_route(const std::vector<Eigen::Vector2d>& truth, double scale,
                                          double heading_bias_rad, double walk_m2_per_m,
                                          std::mt19937& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  Eigen::Matrix2d distortion;
  distortion << 1.0 + scale, -heading_bias_rad, heading_bias_rad, 1.0 + scale;
  const Eigen::Matrix2d inverse = distortion.inverse();
  std::vector<Eigen::Vector2d> route(truth.size());
  Eigen::Vector2d walk = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) {
      const double step_m = (truth[i] - truth[i - 1]).norm();
      walk += std::sqrt(walk_m2_per_m * step_m) * Eigen::Vector2d(unit(rng), unit(rng));
    }
    route[i] = inverse * (truth[i] - walk);
  }
  return route;
}

TEST(RouteDrift, WithoutFixesTheRouteStaysAndItsVarianceGrowsFromZero) {
  std::vector<double> t_s;
  const std::vector<Eigen::Vector2d> route = true_path(t_s);
  const RouteDriftPrior prior;
  const RouteDriftResult result = correct_route_drift(t_s, route, {}, prior);
  ASSERT_EQ(result.en_m.size(), route.size());
  EXPECT_EQ(result.en_m[300], route[300]);
  EXPECT_NEAR(result.cov_m2.front().trace(), 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(result.closure_m));
  // At the end: 2 axes × (q·s) plus the scale and heading terms, each |r|²σ².
  const double s_m = 300.0;  // 600 steps of 0.5 m
  const double r2 = route.back().squaredNorm();
  const double heading_var = std::pow(deg_to_rad(prior.heading_bias_sigma_deg), 2);
  EXPECT_NEAR(
      result.cov_m2.back().trace(),
      2.0 * prior.walk_m2_per_m * s_m + r2 * (prior.scale_sigma * prior.scale_sigma + heading_var),
      1e-6);
}

TEST(RouteDrift, OneFixShiftsTheRouteOntoIt) {
  std::vector<double> t_s;
  const std::vector<Eigen::Vector2d> route = true_path(t_s);
  const Eigen::Vector2d fix_en_m(250.0, -40.0);
  const RouteDriftResult result =
      correct_route_drift(t_s, route, {{600.0, fix_en_m, true}}, RouteDriftPrior{});
  EXPECT_EQ(result.fixes_used, 1);
  // The start is unknown, so a single fix only moves the whole route: the end lands on the fix
  // (to within the fix's share of a 10 km prior) and the shape is kept.
  EXPECT_NEAR((result.en_m.back() - fix_en_m).norm(), 0.0, 1e-3);
  EXPECT_NEAR(((result.en_m[100] - result.en_m[0]) - (route[100] - route[0])).norm(), 0.0, 1e-3);
  // Ellipse at the fix: the fix's own 3 m; at the start: the whole route's drift on top.
  EXPECT_LT(result.cov_m2.back().trace(), 2.0 * 9.0 + 1e-3);
  EXPECT_GT(result.cov_m2.front().trace(), result.cov_m2.back().trace() + 10.0);
}

TEST(RouteDrift, EntryAndExitFixesRemoveAHeadingBias) {
  std::vector<double> t_s;
  const std::vector<Eigen::Vector2d> truth = true_path(t_s, Shape::transect);
  std::mt19937 rng(7);
  const std::vector<Eigen::Vector2d> route = device_route(truth, 0.08, deg_to_rad(8.0), 0.0, rng);
  const RouteDriftResult result = correct_route_drift(
      t_s, route, {{0.0, truth.front(), true}, {600.0, truth.back(), true}}, RouteDriftPrior{});
  double before_m = 0.0;
  double after_m = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    before_m = std::max(before_m, (route[i] - truth[i]).norm());
    after_m = std::max(after_m, (result.en_m[i] - truth[i]).norm());
  }
  EXPECT_GT(before_m, 40.0);            // the device's route is tens of metres off
  EXPECT_LT(after_m, 0.25 * before_m);  // the two fixes take most of it out
  EXPECT_NEAR(result.closure_m, (route.back() - truth.back()).norm(), 1.0);
}

TEST(RouteDrift, AFixFarFromEverythingIsDroppedWithANote) {
  std::vector<double> t_s;
  const std::vector<Eigen::Vector2d> route = true_path(t_s);
  const RouteDriftResult result = correct_route_drift(t_s, route,
                                                      {{0.0, route.front(), true},
                                                       {300.0, Eigen::Vector2d(5.0e4, 0.0), true},
                                                       {600.0, route.back(), true}},
                                                      RouteDriftPrior{});
  EXPECT_EQ(result.fixes_used, 2);
  ASSERT_EQ(result.notes.size(), 1u);
  EXPECT_NE(result.notes[0].find("t = 300.0 s"), std::string::npos) << result.notes[0];
  EXPECT_NEAR((result.en_m[300] - route[300]).norm(), 0.0, 1.0);
}

TEST(RouteDrift, AReFixRelativeToTheStartCorrectsTheRoute) {
  std::vector<double> t_s;
  const std::vector<Eigen::Vector2d> truth = true_path(t_s, Shape::transect);
  std::mt19937 rng(3);
  const std::vector<Eigen::Vector2d> route = device_route(truth, 0.0, deg_to_rad(10.0), 0.0, rng);
  // The console knows its start exactly (its own frame) and re-fixes at the end.
  const RouteDriftResult result =
      correct_route_drift(t_s, route, {{600.0, truth.back(), false}}, RouteDriftPrior{});
  EXPECT_NEAR(result.cov_m2.front().trace(), 0.0, 1e-9);  // the start is the frame's origin
  EXPECT_LT((result.en_m.back() - truth.back()).norm(), 3.0);
  EXPECT_LT((result.en_m[200] - truth[200]).norm(), 0.5 * (route[200] - truth[200]).norm());
}

// Routes whose errors are drawn from the prior: the corrected points' 95 % ellipses must cover
// the truth on about 95 % of them (the conditioning is exact for this model).
// Coverage of the corrected points' 95 % ellipses over 60 routes of `shape` whose errors are drawn
// with the prior's spread times `heading_factor` (bias) and `walk_factor` (wander variance).
double coverage_of_routes(Shape shape, double heading_factor, double walk_factor, unsigned seed) {
  std::vector<double> t_s;
  const std::vector<Eigen::Vector2d> truth = true_path(t_s, shape);
  const RouteDriftPrior prior;
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  int inside = 0;
  int rows = 0;
  for (int dive = 0; dive < 60; ++dive) {
    const std::vector<Eigen::Vector2d> route =
        device_route(truth, prior.scale_sigma * unit(rng),
                     heading_factor * deg_to_rad(prior.heading_bias_sigma_deg) * unit(rng),
                     walk_factor * prior.walk_m2_per_m, rng);
    const auto noisy = [&](const Eigen::Vector2d& p) {
      return Eigen::Vector2d(p + prior.fix_sigma_m * Eigen::Vector2d(unit(rng), unit(rng)));
    };
    const RouteDriftResult result = correct_route_drift(
        t_s, route, {{0.0, noisy(truth.front()), true}, {600.0, noisy(truth.back()), true}}, prior);
    for (std::size_t i = 0; i < truth.size(); i += 10, ++rows) {
      if (inside_ellipse_95(result.cov_m2[i], truth[i] - result.en_m[i])) ++inside;
    }
  }
  return static_cast<double>(inside) / rows;
}

class RouteDriftCoverage : public ::testing::TestWithParam<Shape> {};

// Errors drawn from the prior: the conditioning is exact, so about 95 %.
TEST_P(RouteDriftCoverage, EllipsesCoverTheTruthOfRoutesDrawnFromTheModel) {
  const double coverage = coverage_of_routes(GetParam(), 1.0, 1.0, 2026);
  EXPECT_GT(coverage, 0.90);
  EXPECT_LT(coverage, 0.99);
}

// Errors larger than the prior says show in the closure only where they move the route's end:
// a heading bias on a transect (the loop's end is near its start), a wander on a loop (on a
// transect the closure is taken for bias and scale). There the learnt λ widens the ellipses and
// keeps them close to honest; the other two cases are a documented limit of one closure.
TEST(RouteDriftCoverageLimits, AMoreBiasedCompassOnATransectWidensItsEllipses) {
  const double coverage = coverage_of_routes(Shape::transect, 3.0, 1.0, 77);
  EXPECT_GT(coverage, 0.85);
  EXPECT_LT(coverage, 0.99);
}

TEST(RouteDriftCoverageLimits, AWanderingCompassOnALoopWidensItsEllipses) {
  const double coverage = coverage_of_routes(Shape::loop, 1.0, 5.0, 78);
  EXPECT_GT(coverage, 0.85);
  EXPECT_LT(coverage, 0.99);
}

INSTANTIATE_TEST_SUITE_P(Shapes, RouteDriftCoverage,
                         ::testing::Values(Shape::loop, Shape::transect));

}  // namespace
}  // namespace divenav
