#include "position/mounting_estimate.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "attitude/strapdown.hpp"
#include "math/rotation.hpp"

namespace divenav {
namespace {

// The attitude with its kick-band errors taken out. An attitude filter that corrects tilt with
// the accelerometer is pulled by the kicks' own surge (about 0.5° at the kick rate even with
// perfect sensors), and g·0.5° leaking into the horizontal in step with the surge turns the
// thrust axis by a degree or more. Within a few seconds the gyroscope alone is exact enough: the
// filter's attitude R = C·G, with G the gyro-integrated orientation, keeps the slow correction C
// averaged over `window_s` (a centred mean of sign-aligned quaternions) and the fast part from G.
std::vector<Eigen::Quaterniond> kick_band_attitude(const std::vector<double>& t_s,
                                                   const std::vector<Eigen::Quaterniond>& filter,
                                                   const std::vector<Eigen::Vector3d>& gyro_radps,
                                                   double window_s, SampleTiming timing) {
  const std::size_t n = filter.size();
  RotationStrapdownSettings strapdown;
  strapdown.timing = timing;
  const std::vector<Eigen::Quaterniond> gyro =
      integrate_rates(t_s, held_rates(gyro_radps), Eigen::Quaterniond::Identity(), strapdown);
  std::vector<Eigen::Vector4d> sum(n + 1, Eigen::Vector4d::Zero());
  Eigen::Vector4d previous = Eigen::Vector4d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector4d c = (filter[i] * gyro[i].conjugate()).coeffs();
    if (c.dot(previous) < 0.0) c = -c;
    if (!c.allFinite()) c = previous;
    previous = c;
    sum[i + 1] = sum[i] + c;
  }
  std::vector<Eigen::Quaterniond> out(n);
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (t_s[i] - t_s[lo] > 0.5 * window_s) ++lo;
    while (hi < n && t_s[hi] - t_s[i] <= 0.5 * window_s) ++hi;
    Eigen::Quaterniond mean;
    mean.coeffs() = sum[hi] - sum[lo];
    out[i] = mean.norm() > 0.0 ? mean.normalized() * gyro[i] : filter[i];
  }
  return out;
}

// Horizontal specific force in ENU (east, north) per row; NaN where a sample is not finite.
std::vector<Eigen::Vector2d> horizontal_force(const std::vector<Eigen::Quaterniond>& device_to_enu,
                                              const std::vector<Eigen::Vector3d>& accel_mps2) {
  std::vector<Eigen::Vector2d> out(accel_mps2.size(), Eigen::Vector2d::Constant(NAN));
  for (std::size_t i = 0; i < accel_mps2.size() && i < device_to_enu.size(); ++i) {
    const Eigen::Vector3d f = device_to_enu[i] * accel_mps2[i];
    if (f.allFinite()) out[i] = f.head<2>();
  }
  return out;
}

// The centred moving mean over `window_s`, by prefix sums over the finite rows.
std::vector<Eigen::Vector2d> moving_mean(const std::vector<double>& t_s,
                                         const std::vector<Eigen::Vector2d>& values,
                                         double window_s) {
  const std::size_t n = values.size();
  std::vector<Eigen::Vector2d> sum(n + 1, Eigen::Vector2d::Zero());
  std::vector<double> count(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const bool ok = values[i].allFinite();
    sum[i + 1] = sum[i] + (ok ? values[i] : Eigen::Vector2d::Zero());
    count[i + 1] = count[i] + (ok ? 1.0 : 0.0);
  }
  std::vector<Eigen::Vector2d> mean(n, Eigen::Vector2d::Constant(NAN));
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (t_s[i] - t_s[lo] > 0.5 * window_s) ++lo;
    while (hi < n && t_s[hi] - t_s[i] <= 0.5 * window_s) ++hi;
    const double c = count[hi] - count[lo];
    if (c > 0.0) mean[i] = (sum[hi] - sum[lo]) / c;
  }
  return mean;
}

// Scatter of the acceleration in the device-heading frame (forward, right).
struct Scatter {
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  double kicking_s = 0.0;
  // Angle of the major axis from forward, clockwise (toward right), in (−90°, 90°].
  [[nodiscard]] double axis_deg() const {
    return rad_to_deg(0.5 * std::atan2(2.0 * s(0, 1), s(0, 0) - s(1, 1)));
  }
};

// The chunks' axes about the whole dive's, as doubled angles (axial data): their spread.
double chunk_spread_deg(const std::vector<Scatter>& chunks, double axis_deg) {
  if (chunks.size() < 2) return 0.0;
  double sum_sq = 0.0;
  for (const Scatter& c : chunks) {
    const double d = 0.5 * wrap_180(2.0 * (c.axis_deg() - axis_deg));
    sum_sq += d * d;
  }
  return std::sqrt(sum_sq / static_cast<double>(chunks.size() - 1));
}

}  // namespace

std::optional<MountingEstimate> estimate_mounting(
    const std::vector<double>& t_s, const std::vector<Eigen::Quaterniond>& device_to_enu,
    const std::vector<Eigen::Vector3d>& accel_mps2, const std::vector<Eigen::Vector3d>& gyro_radps,
    const std::vector<bool>& kicking, const MountingSettings& settings, std::string* why) {
  const auto fail = [why](const std::string& text) -> std::optional<MountingEstimate> {
    if (why) *why = text;
    return std::nullopt;
  };
  const std::vector<Eigen::Quaterniond> attitude = kick_band_attitude(
      t_s, device_to_enu, gyro_radps, settings.attitude_window_s, settings.timing);
  const std::vector<Eigen::Vector2d> force = horizontal_force(attitude, accel_mps2);
  const std::vector<Eigen::Vector2d> slow = moving_mean(t_s, force, settings.high_pass_window_s);
  Scatter whole;
  std::vector<Scatter> chunks(1);
  for (std::size_t i = 1; i < force.size() && i < kicking.size(); ++i) {
    if (!kicking[i]) continue;
    const Eigen::Vector2d d = force[i] - slow[i];
    const double heading = heading_deg(device_to_enu[i]);
    if (!d.allFinite() || std::isnan(heading)) continue;
    const double psi = deg_to_rad(heading);
    const Eigen::Vector2d a(d.dot(Eigen::Vector2d(std::sin(psi), std::cos(psi))),
                            d.dot(Eigen::Vector2d(std::cos(psi), -std::sin(psi))));
    const double dt = std::min(t_s[i] - t_s[i - 1], 1.0);
    chunks.back().s += a * a.transpose();
    chunks.back().kicking_s += dt;
    whole.s += a * a.transpose();
    whole.kicking_s += dt;
    if (chunks.back().kicking_s >= settings.chunk_s) chunks.emplace_back();
  }
  if (chunks.back().kicking_s < 0.5 * settings.chunk_s) chunks.pop_back();
  if (chunks.size() < settings.min_chunks) {
    return fail("mounting: too little kicking (" + std::to_string(whole.kicking_s) +
                " s) to find the thrust axis");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(whole.s);
  const double minor = std::max(eigen.eigenvalues()(0), 1e-12);
  MountingEstimate estimate;
  estimate.axis_ratio = std::sqrt(eigen.eigenvalues()(1) / minor);
  if (estimate.axis_ratio < settings.min_axis_ratio) {
    return fail("mounting: the kicks show no clear thrust axis (major/minor " +
                std::to_string(estimate.axis_ratio) + ")");
  }
  estimate.yaw_offset_deg = whole.axis_deg();
  estimate.chunks = chunks.size();
  const double statistical_deg = chunk_spread_deg(chunks, estimate.yaw_offset_deg) /
                                 std::sqrt(static_cast<double>(chunks.size()));
  estimate.sigma_deg = std::hypot(statistical_deg, settings.floor_sigma_deg);
  return estimate;
}

}  // namespace divenav
