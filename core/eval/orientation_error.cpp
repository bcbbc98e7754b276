#include "eval/orientation_error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "math/rotation.hpp"

namespace divenav {

OrientationErrorDeg orientation_error(const Eigen::Quaterniond& estimate,
                                      const Eigen::Quaterniond& truth) {
  const Eigen::Quaterniond error = (estimate * truth.conjugate()).normalized();
  const double w = std::abs(error.w());
  const double z = std::abs(error.z());
  OrientationErrorDeg out;
  out.total_deg = rad_to_deg(2.0 * std::acos(std::clamp(w, 0.0, 1.0)));
  // atan of |z/w| written as atan2 so that w = 0 (a half-turn about up) is well defined.
  out.heading_deg = rad_to_deg(2.0 * std::atan2(z, w));
  out.inclination_deg = rad_to_deg(2.0 * std::acos(std::clamp(std::hypot(w, z), 0.0, 1.0)));
  return out;
}

OrientationRmse orientation_rmse(const std::vector<Eigen::Quaterniond>& estimate,
                                 const OrientationTruth& truth, int truth_lag_rows) {
  if (estimate.size() != truth.size()) {
    throw std::invalid_argument("orientation_rmse: " + std::to_string(estimate.size()) +
                                " estimates for " + std::to_string(truth.size()) + " truth rows");
  }
  double total = 0.0, heading = 0.0, inclination = 0.0;
  OrientationRmse out;
  const auto rows = static_cast<long>(truth.size());
  for (long i = 0; i < rows; ++i) {
    const long j = i - truth_lag_rows;
    if (j < 0 || j >= rows) continue;
    const auto row = static_cast<std::size_t>(j);
    if (!truth.moving[row] || !truth.has_reference(row)) continue;
    const OrientationErrorDeg e =
        orientation_error(estimate[static_cast<std::size_t>(i)], truth.device_to_enu[row]);
    total += e.total_deg * e.total_deg;
    heading += e.heading_deg * e.heading_deg;
    inclination += e.inclination_deg * e.inclination_deg;
    ++out.samples;
  }
  if (out.samples == 0) return out;
  const double n = static_cast<double>(out.samples);
  out.total_deg = std::sqrt(total / n);
  out.heading_deg = std::sqrt(heading / n);
  out.inclination_deg = std::sqrt(inclination / n);
  return out;
}

double mean_heading_offset_deg(const std::vector<Eigen::Quaterniond>& estimate,
                               const OrientationTruth& truth) {
  double sum_sin = 0.0, sum_cos = 0.0;
  for (std::size_t i = 0; i < std::min(estimate.size(), truth.size()); ++i) {
    if (!truth.moving[i] || !truth.has_reference(i)) continue;
    const Eigen::Quaterniond error =
        (estimate[i] * truth.device_to_enu[i].conjugate()).normalized();
    // Signed heading part of the error: the twist about up of the earth-frame error quaternion.
    const double angle = 2.0 * std::atan2(error.z(), error.w());
    sum_sin += std::sin(angle);
    sum_cos += std::cos(angle);
  }
  return rad_to_deg(std::atan2(sum_sin, sum_cos));
}

}  // namespace divenav
