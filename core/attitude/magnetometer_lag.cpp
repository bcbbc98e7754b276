#include "attitude/magnetometer_lag.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "math/rotation.hpp"

namespace divenav {
namespace {

// At most about this many candidate pairs are looked at: plenty for a lag, fast on any log.
constexpr std::size_t kMaxCandidates = 8000;

// Least-cost whole-row lag, refined by a parabola through the best and its neighbours.
double best_lag_rows(const std::vector<double>& cost, int reach) {
  const auto best = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  double lag = best - reach;
  if (best > 0 && best + 1 < static_cast<int>(cost.size())) {
    const auto b = static_cast<std::size_t>(best);
    const double curvature = cost[b - 1] - 2.0 * cost[b] + cost[b + 1];
    if (curvature > 0.0) lag += 0.5 * (cost[b - 1] - cost[b + 1]) / curvature;
  }
  return lag;
}

}  // namespace

MagnetometerLag estimate_magnetometer_lag(const SensorLog& log,
                                          std::span<const Eigen::Vector3d> gyro_radps,
                                          const Eigen::Vector3d& bias_radps,
                                          const Eigen::Quaterniond& initial,
                                          const FieldReference& reference,
                                          const MagnetometerLagSettings& settings) {
  MagnetometerLag out;
  const double dt_s = log.median_interval_s();
  if (!log.has_mag() || !reference.has_field() || !(dt_s > 0.0) || log.size() < 10) return out;
  DisturbanceGateSettings gate;
  gate.field_tolerance = settings.field_tolerance;
  gate.dip_tolerance_deg = settings.dip_tolerance_deg;
  const FieldTest test(reference, gate);
  const auto step =
      static_cast<std::size_t>(std::max(1.0, std::round(settings.comparison_interval_s / dt_s)));
  const int reach = static_cast<int>(std::ceil(settings.max_lag_s / dt_s));
  const std::size_t stride = log.size() / kMaxCandidates + 1;
  // Ring of the recent orientations: a pair (i, i + step) is scored once row i + step + reach
  // is integrated, when every Q(i − k), Q(i + step − k) for |k| ≤ reach is at hand.
  const std::size_t span = step + 2 * static_cast<std::size_t>(reach) + 2;
  std::vector<Eigen::Quaterniond> ring(span);
  const auto at = [&](std::size_t row) -> const Eigen::Quaterniond& { return ring[row % span]; };
  std::vector<double> cost(static_cast<std::size_t>(2 * reach + 1), 0.0);
  std::size_t pairs = 0;
  Eigen::Quaterniond q = initial;
  ring[0] = q;
  const auto clean = [&](std::size_t row) {
    const Eigen::Vector3d up_body = at(row).conjugate() * Eigen::Vector3d::UnitZ();
    return !log.mag_uT[row].hasNaN() && test.undisturbed(log.mag_uT[row], up_body);
  };
  for (std::size_t row = 1; row < log.size(); ++row) {
    const Eigen::Vector3d rate = 0.5 * (gyro_radps[row - 1] + gyro_radps[row]) - bias_radps;
    q = (q * exp_rotation(rate * std::max(0.0, log.t_s[row] - log.t_s[row - 1]))).normalized();
    ring[row % span] = q;
    if (row < step + 2 * static_cast<std::size_t>(reach)) continue;
    const std::size_t i = row - step - static_cast<std::size_t>(reach);  // the pair now complete
    const std::size_t j = i + step;
    if (i % stride != 0 || i < static_cast<std::size_t>(reach)) continue;
    if ((gyro_radps[i] - bias_radps).norm() < settings.min_rate_radps || !clean(i) || !clean(j))
      continue;
    const Eigen::Vector3d first = log.mag_uT[i].normalized();
    const Eigen::Vector3d second = log.mag_uT[j].normalized();
    for (int k = -reach; k <= reach; ++k) {
      const auto back = static_cast<std::size_t>(static_cast<long>(i) - k);
      cost[static_cast<std::size_t>(k + reach)] +=
          (at(back + step) * second - at(back) * first).squaredNorm();
    }
    ++pairs;
  }
  out.turning_s = static_cast<double>(pairs * stride) * dt_s;
  if (out.turning_s < settings.min_turning_s) return out;
  out.lag_s = best_lag_rows(cost, reach) * dt_s;
  out.measured = true;
  return out;
}

void LagCompensator::step(double t_s, const Eigen::Vector3d& rate_radps) {
  if (lag_s_ == 0.0) return;
  const std::size_t slot = count_ % kHistory;
  if (count_ == 0) {
    q_[slot] = Eigen::Quaterniond::Identity();
  } else {
    const std::size_t last = (count_ - 1) % kHistory;
    const double dt_s = std::max(0.0, t_s - t_s_[last]);
    q_[slot] = (q_[last] * exp_rotation(0.5 * (previous_rate_ + rate_radps) * dt_s)).normalized();
  }
  t_s_[slot] = t_s;
  previous_rate_ = rate_radps;
  ++count_;
}

void LagCompensator::step_by(double t_s, const Eigen::Quaterniond& rotation) {
  if (lag_s_ == 0.0) return;
  const std::size_t slot = count_ % kHistory;
  q_[slot] = count_ == 0 ? Eigen::Quaterniond::Identity()
                         : (q_[(count_ - 1) % kHistory] * rotation).normalized();
  t_s_[slot] = t_s;
  ++count_;
}

Eigen::Vector3d LagCompensator::compensate(const Eigen::Vector3d& mag_body) const {
  if (lag_s_ == 0.0 || count_ == 0) return mag_body;
  const std::size_t now = (count_ - 1) % kHistory;
  const double then_s = t_s_[now] - lag_s_;
  const std::size_t depth = std::min(count_, kHistory);
  // Walk back to the pair of rows that brackets t − lag (a negative lag would need the future).
  for (std::size_t back = 1; back < depth; ++back) {
    const std::size_t older = (count_ - 1 - back) % kHistory;
    const std::size_t newer = (count_ - back) % kHistory;
    if (t_s_[older] > then_s) continue;
    const double span = t_s_[newer] - t_s_[older];
    const double fraction = span > 0.0 ? std::clamp((then_s - t_s_[older]) / span, 0.0, 1.0) : 0.0;
    // Adjacent rows differ by a small turn: normalised linear interpolation is slerp to ~1e-7.
    Eigen::Quaterniond then(q_[older].coeffs() * (1.0 - fraction) + q_[newer].coeffs() * fraction);
    then.normalize();
    return (q_[now].conjugate() * then) * mag_body;
  }
  return mag_body;
}

}  // namespace divenav
