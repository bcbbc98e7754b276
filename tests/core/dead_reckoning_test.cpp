#include "position/diver_dead_reckoning.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "position/kick_speed_model.hpp"
#include "track/track.hpp"

namespace divenav {
namespace {

// A swim of legs at 0.8 kicks/s with rests, at 10 Hz.
DeadReckoningInput legs_input(double duration_s, std::mt19937_64& random) {
  DeadReckoningInput input;
  std::uniform_real_distribution<double> heading(0.0, 360.0);
  double leg_heading = heading(random);
  for (double t = 0.0; t <= duration_s; t += 0.1) {
    if (std::fmod(t, 300.0) < 0.05) leg_heading = heading(random);
    input.t_s.push_back(t);
    input.heading_deg.push_back(leg_heading);
    const bool resting = std::fmod(t, 300.0) > 260.0;
    input.speed_per_stride.push_back(resting ? 0.0 : 0.8);
  }
  return input;
}

TEST(DeadReckoning, ExactWithoutNoiseAndKnownStride) {
  DeadReckoningInput input;
  for (int i = 0; i <= 1000; ++i) {
    input.t_s.push_back(0.1 * i);
    input.heading_deg.push_back(90.0);  // due east
    input.speed_per_stride.push_back(1.0);
  }
  DeadReckoningSettings settings;
  settings.stride_m = 0.9;
  settings.stride_sigma_m = 0.0;
  settings.current_sigma_mps = 0.0;
  input.heading_sigma_deg.assign(input.t_s.size(), 0.0);
  const DeadReckoningResult result = reconstruct_dive(input, settings);
  EXPECT_NEAR(result.position_en_m.back().x(), 90.0, 1e-9);  // 100 s × 0.9 m/s
  EXPECT_NEAR(result.position_en_m.back().y(), 0.0, 1e-9);
  EXPECT_NEAR(result.position_en_m[500].x(), 45.0, 1e-9);
}

TEST(DeadReckoning, TwoFixesRecoverStrideAndCurrentDirectionally) {
  // Out 200 m east and back: the exit fix tells the stride apart from a northward current.
  DeadReckoningInput input;
  const double true_stride = 1.0;
  const Eigen::Vector2d current(0.0, 0.05);
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  for (int i = 0; i <= 4000; ++i) {
    const double t = 0.1 * i;
    const double heading = t < 200.0 ? 90.0 : 0.0;  // east, then north
    input.t_s.push_back(t);
    input.heading_deg.push_back(heading);
    input.speed_per_stride.push_back(1.0);
    if (i > 0) {
      const double rad = heading * M_PI / 180.0;
      position += 0.1 * (true_stride * Eigen::Vector2d(std::sin(rad), std::cos(rad)) + current);
    }
  }
  input.fixes = {{0.0, {0.0, 0.0}, 1.0}, {400.0, position, 1.0}};
  input.heading_sigma_deg.assign(input.t_s.size(), 1.0);
  DeadReckoningSettings settings;
  settings.stride_m = 0.8;
  // A site whose current is known to 0.1 m/s (the default 0.2 m/s leaves the stride less told:
  // 0.87 m here).
  settings.current_sigma_mps = 0.1;
  const DeadReckoningResult result = reconstruct_dive(input, settings);
  EXPECT_NEAR(result.position_en_m.back().x(), position.x(), 3.0);
  EXPECT_NEAR(result.position_en_m.back().y(), position.y(), 3.0);
  // Stride and current share the closing error; the estimate moves from the 0.8 m prior towards
  // the truth and the truth stays inside its stated 3σ.
  EXPECT_LT(std::abs(result.stride_m - true_stride), 0.1);
  EXPECT_LT(std::abs(result.stride_m - true_stride), 3.0 * result.stride_sigma_m);
  // Half-way, the smoother has moved the track towards the truth (x = 200 m at t = 200 s).
  EXPECT_NEAR(result.position_en_m[2000].x(), 200.0 + 0.0, 20.0);
}

// Honesty of the covariance on the filter's own model: draw stride, current and heading bias
// from the priors, simulate, reconstruct; the truth must fall inside the 95 % ellipse about 95 %
// of the time. (The simulator-level coverage is measured by `divenav evaluate`.)
// An exit fix taken a moment after the log's last row (the simulator's at 12.5 Hz fell 0.1 s
// past it) is still used, at the last epoch with its σ widened for the time between; before,
// it matched no epoch and was dropped without a word, leaving the track on the entry fix alone.
TEST(DeadReckoning, ExitFixJustAfterTheLastRowIsUsed) {
  DeadReckoningInput input;
  for (int i = 0; i <= 1000; ++i) {
    input.t_s.push_back(0.1 * i);
    input.heading_deg.push_back(90.0);  // due east at 1 stride/s for 100 s
    input.speed_per_stride.push_back(1.0);
  }
  input.heading_sigma_deg.assign(input.t_s.size(), 1.0);
  DeadReckoningSettings settings;
  settings.stride_m = 0.8;  // the truth is 1.0 m: 100 m, not 80 m
  for (const double after_s : {0.3, 20.0}) {
    input.fixes = {{0.0, {0.0, 0.0}, 1.0}, {100.0 + after_s, {100.0, 0.0}, 1.0}};
    const DeadReckoningResult result = reconstruct_dive(input, settings);
    // Used: the end moves from the prior's 80 m to the fix (within its widened σ: 0.3 m/s).
    EXPECT_NEAR(result.position_en_m.back().x(), 100.0, 1.0 + 0.3 * after_s) << after_s;
    const bool warned = std::any_of(
        result.warnings.begin(), result.warnings.end(),
        [](const std::string& w) { return w.find("outside the log") != std::string::npos; });
    EXPECT_EQ(warned, after_s > 1.0) << after_s;
  }
}

TEST(DeadReckoning, EllipsesCoverTheTruthAsOftenAsTheySay) {
  std::mt19937_64 random(42);
  std::normal_distribution<double> normal(0.0, 1.0);
  const DeadReckoningSettings settings;
  std::size_t inside = 0;
  std::size_t checked = 0;
  for (int run = 0; run < 40; ++run) {
    DeadReckoningInput input = legs_input(1200.0, random);
    const double heading_sigma_deg = 4.0;
    input.heading_sigma_deg.assign(input.t_s.size(), heading_sigma_deg);
    const double stride = settings.stride_m + settings.stride_sigma_m * normal(random);
    const Eigen::Vector2d current =
        settings.current_sigma_mps * Eigen::Vector2d(normal(random), normal(random));
    double bias = heading_sigma_deg * M_PI / 180.0 * normal(random);
    const double tau = settings.heading_bias_time_constant_s;
    std::vector<Eigen::Vector2d> truth{Eigen::Vector2d::Zero()};
    for (std::size_t i = 1; i < input.t_s.size(); ++i) {
      const double dt = input.t_s[i] - input.t_s[i - 1];
      const double phi = std::exp(-dt / tau);
      bias =
          phi * bias + std::sqrt(1 - phi * phi) * heading_sigma_deg * M_PI / 180.0 * normal(random);
      const double rad = input.heading_deg[i] * M_PI / 180.0 + bias;
      const Eigen::Vector2d noise = settings.speed_noise_mps_per_rthz * std::sqrt(dt) *
                                    Eigen::Vector2d(normal(random), normal(random));
      truth.push_back(
          truth.back() +
          dt * (stride * input.speed_per_stride[i] * Eigen::Vector2d(std::sin(rad), std::cos(rad)) +
                current) +
          noise);
    }
    const bool exit_fix = run % 2 == 0;
    input.fixes.push_back(
        {0.0, truth.front() + 3.0 * Eigen::Vector2d(normal(random), normal(random)), 3.0});
    if (exit_fix)
      input.fixes.push_back({input.t_s.back(),
                             truth.back() + 3.0 * Eigen::Vector2d(normal(random), normal(random)),
                             3.0});
    const DeadReckoningResult result = reconstruct_dive(input, settings);
    for (std::size_t i = 100; i < truth.size(); i += 997) {
      // The frame's origin is the first fix: compare in that frame.
      inside += inside_ellipse_95(result.cov_en_m2[i], truth[i] - result.position_en_m[i]) ? 1 : 0;
      ++checked;
    }
  }
  const double coverage = static_cast<double>(inside) / static_cast<double>(checked);
  EXPECT_GT(coverage, 0.90) << checked << " checks";
  EXPECT_LT(coverage, 0.99) << checked << " checks";
}

TEST(KickSpeedModel, DistanceIsStrideTimesKicks) {
  std::vector<double> t;
  std::vector<double> cadence;
  for (int i = 0; i <= 6000; ++i) {
    t.push_back(0.01 * i);
    cadence.push_back(i < 3000 ? 0.8 : 0.0);  // 30 s of kicking at 0.8 Hz = 24 kicks, then a glide
  }
  const auto speed =
      horizontal_speed_per_stride(t, cadence, std::vector<double>(t.size(), 10.0), 0.9, {});
  double distance_per_stride = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) distance_per_stride += speed[i] * (t[i] - t[i - 1]);
  EXPECT_NEAR(distance_per_stride, 24.0, 0.01);  // the lag has fully decayed after 30 s
  EXPECT_LT(speed[50], 0.2);                     // the speed ramps up, not a step
  EXPECT_NEAR(speed[2999], 0.8, 0.001);
}

}  // namespace
}  // namespace divenav
