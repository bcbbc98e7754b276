#include "eval/drift_monte_carlo.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "math/rotation.hpp"

namespace divenav {
namespace {

// The sample indices (1..steps) at which statistics are kept: `points` evenly spaced ones.
std::vector<std::size_t> record_steps(double duration_s, double rate_hz, int points, int runs) {
  if (!(duration_s > 0.0) || !(rate_hz > 0.0) || points < 1 || runs < 1) {
    throw std::invalid_argument("Monte Carlo needs positive duration, rate, runs and points");
  }
  const auto steps = static_cast<std::size_t>(std::llround(duration_s * rate_hz));
  if (steps < 1) throw std::invalid_argument("duration shorter than one sample");
  std::vector<std::size_t> indices;
  for (int p = 1; p <= points; ++p) {
    const auto k = static_cast<std::size_t>(std::llround(static_cast<double>(steps) * p / points));
    if (k >= 1 && (indices.empty() || k > indices.back())) indices.push_back(k);
  }
  return indices;
}

// Running sums of one statistic at each recorded instant.
struct Moments {
  std::vector<double> sum, sum_squares;
  explicit Moments(std::size_t n) : sum(n, 0.0), sum_squares(n, 0.0) {}
  void add(std::size_t i, double value) {
    sum[i] += value;
    sum_squares[i] += value * value;
  }
  [[nodiscard]] double mean(std::size_t i, int runs) const { return sum[i] / runs; }
  [[nodiscard]] double rms(std::size_t i, int runs) const {
    return std::sqrt(sum_squares[i] / runs);
  }
  [[nodiscard]] double stddev(std::size_t i, int runs) const {
    const double m = mean(i, runs);
    return std::sqrt(std::max(0.0, (sum_squares[i] / runs - m * m) * runs / std::max(1, runs - 1)));
  }
};

}  // namespace

std::vector<AccelDriftPoint> simulate_accel_drift(const AccelDriftSettings& settings) {
  const auto indices =
      record_steps(settings.duration_s, settings.rate_hz, settings.curve_points, settings.runs);
  const double h = 1.0 / settings.rate_hz;
  // White noise of density ε sampled every h has per-sample σ = ε / √h.
  std::normal_distribution<double> noise(0.0,
                                         settings.noise_density_mps2_per_sqrt_hz / std::sqrt(h));
  std::mt19937_64 random(settings.seed);
  Moments axis(indices.size()), magnitude(indices.size());
  for (int run = 0; run < settings.runs; ++run) {
    KinematicIntegrator integrator(settings.scheme, Eigen::Vector3d::Zero(),
                                   Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    std::size_t next = 0;
    for (std::size_t k = 1; next < indices.size(); ++k) {
      integrator.step(h, Eigen::Vector3d(noise(random), noise(random), noise(random)));
      if (k != indices[next]) continue;
      const Eigen::Vector3d& error = integrator.position_m();
      for (int a = 0; a < 3; ++a) axis.add(next, error[a]);
      magnitude.add(next, error.norm());
      ++next;
    }
  }
  std::vector<AccelDriftPoint> points;
  for (std::size_t i = 0; i < indices.size(); ++i) {
    points.push_back({static_cast<double>(indices[i]) * h, indices[i],
                      axis.rms(i, 3 * settings.runs), magnitude.mean(i, settings.runs),
                      magnitude.stddev(i, settings.runs)});
  }
  return points;
}

std::vector<HeadingDriftPoint> simulate_heading_drift(const HeadingDriftSettings& settings) {
  const auto indices =
      record_steps(settings.duration_s, settings.rate_hz, settings.curve_points, settings.runs);
  const double h = 1.0 / settings.rate_hz;
  std::normal_distribution<double> unit(0.0, 1.0);
  std::mt19937_64 random(settings.seed);
  const double rate_noise = deg_to_rad(settings.gyro.arw_dps_per_sqrt_hz) / std::sqrt(h);
  const double bias_sigma = deg_to_rad(settings.gyro.bias_sigma_dps);
  const double bias_step = deg_to_rad(settings.gyro.bias_walk_dps_per_sqrt_s) * std::sqrt(h);
  Moments heading(indices.size()), cross(indices.size()), along(indices.size());
  for (int run = 0; run < settings.runs; ++run) {
    double bias = bias_sigma * unit(random);
    double psi = 0.0, x = 0.0, y = 0.0;
    std::size_t next = 0;
    for (std::size_t k = 1; next < indices.size(); ++k) {
      // The gyro reads rate + bias + white noise; its integral is the heading error. The
      // bias walks by K√h per step (rate random walk).
      psi += h * (bias + rate_noise * unit(random));
      bias += bias_step * unit(random);
      x += settings.speed_mps * h * std::cos(psi);
      y += settings.speed_mps * h * std::sin(psi);
      if (k != indices[next]) continue;
      heading.add(next, psi);
      cross.add(next, y);
      along.add(next, x - settings.speed_mps * h * static_cast<double>(k));
      ++next;
    }
  }
  std::vector<HeadingDriftPoint> points;
  for (std::size_t i = 0; i < indices.size(); ++i) {
    points.push_back({static_cast<double>(indices[i]) * h,
                      rad_to_deg(heading.rms(i, settings.runs)), cross.rms(i, settings.runs),
                      along.mean(i, settings.runs), along.stddev(i, settings.runs)});
  }
  return points;
}

}  // namespace divenav
