#include "eval/attitude_evaluation.hpp"

#include <cmath>

#include "io/input_error.hpp"
#include "math/rotation.hpp"

namespace divenav {
namespace {

// Mean squared difference between the reference's body rate over rows k..k+1 and the mean gyro
// of rows k+shift and k+shift+1.
double rate_mismatch(const SensorLog& log, const OrientationTruth& truth, int shift,
                     std::size_t& count) {
  double sum = 0.0;
  count = 0;
  const long rows = static_cast<long>(truth.size());
  for (long k = 0; k + 1 < rows; ++k) {
    const long j = k + shift;
    if (j < 0 || j + 1 >= rows) continue;
    const auto a = static_cast<std::size_t>(k);
    if (!truth.moving[a] || !truth.has_reference(a) || !truth.has_reference(a + 1)) continue;
    const auto g = static_cast<std::size_t>(j);
    if (log.gyro_radps[g].hasNaN() || log.gyro_radps[g + 1].hasNaN()) continue;
    const double dt_s = truth.t_s[a + 1] - truth.t_s[a];
    if (!(dt_s > 0.0)) continue;
    const Eigen::Vector3d rate =
        log_rotation(truth.device_to_enu[a].conjugate() * truth.device_to_enu[a + 1]) / dt_s;
    sum += (rate - 0.5 * (log.gyro_radps[g] + log.gyro_radps[g + 1])).squaredNorm();
    ++count;
  }
  return count ? sum / static_cast<double>(count) : INFINITY;
}

}  // namespace

TruthLag estimate_truth_lag(const SensorLog& log, const OrientationTruth& truth, int max_rows) {
  TruthLag out;
  std::vector<double> cost;
  for (int shift = -max_rows; shift <= max_rows; ++shift) {
    std::size_t count = 0;
    cost.push_back(rate_mismatch(log, truth, shift, count));
    out.samples = std::max(out.samples, count);
  }
  if (out.samples == 0) return out;
  const auto best =
      static_cast<std::size_t>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  out.lag_rows = static_cast<double>(best) - max_rows;
  if (best > 0 && best + 1 < cost.size()) {
    const double curvature = cost[best - 1] - 2.0 * cost[best] + cost[best + 1];
    if (curvature > 0.0) out.lag_rows += 0.5 * (cost[best - 1] - cost[best + 1]) / curvature;
  }
  out.lag_s = out.lag_rows * log.median_interval_s();
  return out;
}

void require_matching_rows(const SensorLog& log, const OrientationTruth& truth) {
  if (truth.size() != log.size()) {
    throw InputError(truth.source, 0, 0,
                     "has " + std::to_string(truth.size()) + " rows but the log " + log.source +
                         " has " + std::to_string(log.size()) +
                         ": a reference needs one row per log row");
  }
  const double tolerance_s = 0.5 * log.median_interval_s();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (std::abs(truth.t_s[i] - log.t_s[i]) > tolerance_s) {
      throw InputError(truth.source, truth.lines[i], 1,
                       "t=" + std::to_string(truth.t_s[i]) + " s, but row " +
                           std::to_string(i + 1) +
                           " of the log is at t=" + std::to_string(log.t_s[i]) + " s");
    }
  }
}

MethodScore score_estimate(const AttitudeEstimate& estimate, const OrientationTruth& truth,
                           int lag_shift_rows) {
  MethodScore score;
  score.method = estimate.method;
  score.rmse = orientation_rmse(estimate.device_to_enu, truth);
  score.rmse_lag_shifted = orientation_rmse(estimate.device_to_enu, truth, lag_shift_rows);
  score.heading_offset_deg = mean_heading_offset_deg(estimate.device_to_enu, truth);
  std::size_t covered = 0, scored = 0;
  double sigma_sum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!truth.moving[i] || !truth.has_reference(i)) continue;
    ++scored;
    sigma_sum += estimate.heading_sigma_deg[i];
    const double error =
        orientation_error(estimate.device_to_enu[i], truth.device_to_enu[i]).heading_deg;
    covered += error <= estimate.heading_sigma_deg[i];
  }
  if (scored > 0) {
    score.sigma_coverage = static_cast<double>(covered) / static_cast<double>(scored);
    score.mean_heading_sigma_deg = sigma_sum / static_cast<double>(scored);
  }
  return score;
}

AttitudeEvaluation evaluate_attitude(const SensorLog& log, const OrientationTruth& truth,
                                     const std::vector<AttitudeMethod>& methods,
                                     const AttitudeSettings& settings) {
  require_matching_rows(log, truth);
  AttitudeEvaluation out;
  out.truth_lag = estimate_truth_lag(log, truth);
  const int shift = static_cast<int>(std::lround(out.truth_lag.lag_rows));
  for (const AttitudeMethod method : methods) {
    const AttitudeEstimate estimate = estimate_attitude(log, method, settings);
    out.magnetometer_lag_s = estimate.magnetometer_lag.lag_s;
    out.scores.push_back(score_estimate(estimate, truth, shift));
  }
  return out;
}

}  // namespace divenav
