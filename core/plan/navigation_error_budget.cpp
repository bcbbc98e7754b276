#include "plan/navigation_error_budget.hpp"

#include <cmath>
#include <random>

#include "math/rotation.hpp"

namespace divenav {
namespace {

// E cos X and E sin X of a Gaussian X.
double mean_cos(double mean, double variance) {
  return std::exp(-0.5 * variance) * std::cos(mean);
}
double mean_sin(double mean, double variance) {
  return std::exp(-0.5 * variance) * std::sin(mean);
}

// E[d_i d_jᵀ] / (v² t_i t_j) for unit heading vectors d = (sin α, cos α), from
// Var(α_i ± α_j) = V_i + V_j ± 2 C_ij.
Eigen::Matrix2d heading_second_moment(double steer_i, double steer_j, double var_i, double var_j,
                                      double cov_ij) {
  const double diff_mean = steer_i - steer_j, sum_mean = steer_i + steer_j;
  const double diff_var = var_i + var_j - 2.0 * cov_ij, sum_var = var_i + var_j + 2.0 * cov_ij;
  const double cos_diff = mean_cos(diff_mean, diff_var), cos_sum = mean_cos(sum_mean, sum_var);
  const double sin_diff = mean_sin(diff_mean, diff_var), sin_sum = mean_sin(sum_mean, sum_var);
  Eigen::Matrix2d m;
  m(0, 0) = 0.5 * (cos_diff - cos_sum);  // E sin α_i sin α_j
  m(1, 1) = 0.5 * (cos_diff + cos_sum);  // E cos α_i cos α_j
  m(0, 1) = 0.5 * (sin_sum + sin_diff);  // E sin α_i cos α_j
  m(1, 0) = 0.5 * (sin_sum - sin_diff);  // E cos α_i sin α_j
  return m;
}

TurnPointError turn_point_error(const Eigen::Matrix2d& covariance_m2,
                                const Eigen::Vector2d& mean_offset_en_m) {
  return {mean_offset_en_m, covariance_m2, ellipse_95(covariance_m2)};
}

}  // namespace

std::vector<TurnPointError> turn_point_ellipses(const std::vector<LegSolution>& legs,
                                                double swim_mps, const NavUncertainty& u) {
  const double bias_var = std::pow(deg_to_rad(u.heading_bias_deg), 2);
  const double leg_var = std::pow(deg_to_rad(u.heading_leg_deg), 2);
  const double stride_var = u.stride_relative * u.stride_relative;
  const double heading_var = bias_var + leg_var;
  std::vector<TurnPointError> out;
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();  // E[S Sᵀ], S = Σ water displacements
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();    // E[S]
  Eigen::Vector2d planned_water = Eigen::Vector2d::Zero();
  double elapsed_s = 0.0;
  for (std::size_t k = 0; k < legs.size(); ++k) {
    const double steer_k = deg_to_rad(legs[k].steer_deg);
    const double length_k = swim_mps * legs[k].time_s;
    // Add leg k's terms with every earlier leg (twice, symmetrically) and with itself.
    for (std::size_t j = 0; j <= k; ++j) {
      const double steer_j = deg_to_rad(legs[j].steer_deg);
      const double length_j = swim_mps * legs[j].time_s;
      const bool same = j == k;
      const double stride_moment = same ? 1.0 + stride_var : 1.0;
      const double cov = same ? heading_var : bias_var;
      const Eigen::Matrix2d m =
          length_k * length_j * stride_moment *
          heading_second_moment(steer_k, steer_j, heading_var, heading_var, cov);
      second += same ? m : Eigen::Matrix2d(m + m.transpose());
    }
    mean += length_k * std::exp(-0.5 * heading_var) * heading_vector(legs[k].steer_deg);
    planned_water += length_k * heading_vector(legs[k].steer_deg);
    elapsed_s += legs[k].time_s;
    const Eigen::Matrix2d current_cov =
        Eigen::Matrix2d::Identity() * std::pow(u.current_mps * elapsed_s, 2);
    out.push_back(
        turn_point_error(second - mean * mean.transpose() + current_cov, mean - planned_water));
  }
  return out;
}

std::vector<TurnPointError> turn_point_ellipses_monte_carlo(const std::vector<LegSolution>& legs,
                                                            double swim_mps,
                                                            const NavUncertainty& u, int runs,
                                                            std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::size_t n = legs.size();
  std::vector<Eigen::Vector2d> sum(n, Eigen::Vector2d::Zero());
  std::vector<Eigen::Matrix2d> sum_sq(n, Eigen::Matrix2d::Zero());
  for (int r = 0; r < runs; ++r) {
    const double bias_deg = u.heading_bias_deg * normal(rng);
    const Eigen::Vector2d current_error(u.current_mps * normal(rng), u.current_mps * normal(rng));
    Eigen::Vector2d error = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < n; ++k) {
      const double heading = legs[k].steer_deg + bias_deg + u.heading_leg_deg * normal(rng);
      const double stride = 1.0 + u.stride_relative * normal(rng);
      const double length = swim_mps * legs[k].time_s;
      error += length * (stride * heading_vector(heading) - heading_vector(legs[k].steer_deg)) +
               current_error * legs[k].time_s;
      sum[k] += error;
      sum_sq[k] += error * error.transpose();
    }
  }
  std::vector<TurnPointError> out;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d mean = sum[k] / runs;
    const Eigen::Matrix2d cov = (sum_sq[k] - runs * mean * mean.transpose()) / (runs - 1.0);
    out.push_back(turn_point_error(cov, mean));
  }
  return out;
}

}  // namespace divenav
