#include "attitude/rotation_series.hpp"

#include <cmath>

namespace divenav {
namespace {

// Squared arguments below which the series are exact to rounding (next term < 1e-16 relative).
constexpr double kExpSeriesLimit2 = 0.01;
constexpr double kLogSeriesLimit2 = 1e-3;

}  // namespace

Eigen::Quaterniond exp_rotation(const Eigen::Vector3d& rotation_rad) {
  const double angle2 = rotation_rad.squaredNorm();
  if (angle2 < kExpSeriesLimit2) {
    // cos(θ/2) and sin(θ/2)/θ to the θ⁸ term: the next terms are below 1e-17 at θ = 0.1.
    // Constant reciprocals, not divisions: the chain of divisions was a third of this function's
    // time (it runs several times per row in the smoother); the rounding is of the same order.
    const double h2 = 0.25 * angle2;
    const double w =
        1.0 - h2 * (1.0 / 2.0) *
                  (1.0 - h2 * (1.0 / 12.0) * (1.0 - h2 * (1.0 / 30.0) * (1.0 - h2 * (1.0 / 56.0))));
    const double k =
        0.5 * (1.0 - h2 * (1.0 / 6.0) *
                         (1.0 - h2 * (1.0 / 20.0) *
                                    (1.0 - h2 * (1.0 / 42.0) * (1.0 - h2 * (1.0 / 72.0)))));
    return Eigen::Quaterniond(w, k * rotation_rad.x(), k * rotation_rad.y(), k * rotation_rad.z());
  }
  const double angle = std::sqrt(angle2);
  const double k = std::sin(0.5 * angle) / angle;
  return Eigen::Quaterniond(std::cos(0.5 * angle), k * rotation_rad.x(), k * rotation_rad.y(),
                            k * rotation_rad.z());
}

Eigen::Vector3d log_rotation(const Eigen::Quaterniond& q) {
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;
  const double w = sign * q.w();
  const Eigen::Vector3d v = sign * q.vec();
  const double s2 = v.squaredNorm() / (w * w);  // tan²(θ/2)
  if (s2 < kLogSeriesLimit2) {
    // θ = 2·atan(s), s = |v|/w: 2·(v/w)·(1 − s²/3 + s⁴/5 − s⁶/7 + s⁸/9).
    const double k =
        2.0 / w * (1.0 - s2 * (1.0 / 3.0 - s2 * (1.0 / 5.0 - s2 * (1.0 / 7.0 - s2 * (1.0 / 9.0)))));
    return k * v;
  }
  const double sin_half = v.norm();
  return v * (2.0 * std::atan2(sin_half, w) / sin_half);
}

}  // namespace divenav
