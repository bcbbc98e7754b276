#include "support/synthetic_attitude_imu.hpp"

#include <cmath>
#include <random>

#include "geo/earth_model.hpp"
#include "math/rotation.hpp"

namespace divenav::test {
namespace {

constexpr double kRamp_s = 2.0;

// 0 at rest, 1 in the middle of the motion, with smooth (C¹) ramps of kRamp_s (the motion must
// last at least two ramps).
double envelope(const SyntheticAttitudeSettings& s, double t) {
  const double begin = s.rest_s, end = s.rest_s + s.motion_s;
  const auto smooth = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
  };
  return smooth((t - begin) / kRamp_s) * smooth((end - t) / kRamp_s);
}

// ∫ envelope dt from the start of the motion to t, in closed form (∫₀ˣ 3u² − 2u³ du = x³ − x⁴/2).
double moved_s(const SyntheticAttitudeSettings& s, double t) {
  const double begin = s.rest_s, end = s.rest_s + s.motion_s, r = kRamp_s;
  if (t <= begin) return 0.0;
  const double x = (t - begin) / r;
  if (x < 1.0) return r * (x * x * x - 0.5 * x * x * x * x);
  if (t <= end - r) return 0.5 * r + (t - begin - r);
  const double y = std::clamp((end - t) / r, 0.0, 1.0);
  return 0.5 * r + (end - r - begin - r) + r * (0.5 - y * y * y + 0.5 * y * y * y * y);
}

}  // namespace

Eigen::Quaterniond synthetic_attitude_orientation(const SyntheticAttitudeSettings& s, double t) {
  const double e = envelope(s, t);
  const double m = moved_s(s, t);
  const double heading = 30.0 + s.turn_rate_degps * m + e * 40.0 * std::sin(0.21 * t);
  const double wobble = e * s.wobble_deg * std::sin(2.0 * M_PI * s.wobble_hz * t);
  const double pitch = 5.0 + e * 25.0 * std::sin(0.33 * t) + wobble;
  const double roll = -3.0 + e * 20.0 * std::sin(0.47 * t + 1.0) - 0.7 * wobble;
  return attitude_from_heading_pitch_roll(heading, pitch, roll);
}

SyntheticAttitudeImu make_synthetic_attitude_imu(const SyntheticAttitudeSettings& s) {
  SyntheticAttitudeImu out;
  out.log.source = "synthetic";
  out.truth.source = "synthetic truth";
  std::mt19937 random(s.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto noise3 = [&](double sigma) -> Eigen::Vector3d {
    const double x = normal(random), y = normal(random), z = normal(random);
    return Eigen::Vector3d(x, y, z) * sigma;
  };
  const double dt = 1.0 / s.rate_hz;
  const double gyro_sigma = s.gyro_noise_radps_rthz / std::sqrt(dt);
  const double accel_sigma = s.accel_noise_mps2_rthz / std::sqrt(dt);
  const Eigen::Vector3d field = field_enu_uT({s.declination_deg, s.dip_deg, s.field_uT});
  const double duration = s.rest_s + s.motion_s + s.end_rest_s;
  const auto rows = static_cast<std::size_t>(std::round(duration * s.rate_hz)) + 1;
  // The motion's rotation is slow next to the sampling: a ±1 ms central difference of the
  // analytic orientation gives the body rate to ~1e-7 rad/s.
  const double h = 1e-3;
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = static_cast<double>(i) * dt;
    const Eigen::Quaterniond q = synthetic_attitude_orientation(s, t);
    const Eigen::Vector3d rate = log_rotation(synthetic_attitude_orientation(s, t - h).conjugate() *
                                              synthetic_attitude_orientation(s, t + h)) /
                                 (2.0 * h);
    const double e = envelope(s, t);
    const Eigen::Vector3d external =
        e * s.external_accel_mps2 *
        Eigen::Vector3d(std::sin(1.3 * t), std::cos(0.7 * t), 0.5 * std::sin(2.1 * t));
    out.log.t_s.push_back(t);
    out.log.gyro_radps.push_back(rate + s.gyro_bias_radps + noise3(gyro_sigma));
    out.log.accel_mps2.push_back(q.conjugate() * (Eigen::Vector3d(0.0, 0.0, 9.81) + external) +
                                 noise3(accel_sigma));
    if (s.magnetometer) {
      const Eigen::Quaterniond q_then = synthetic_attitude_orientation(s, t - s.mag_lag_s);
      out.log.mag_uT.push_back(q_then.conjugate() * field + noise3(s.mag_noise_uT));
    }
    out.truth.t_s.push_back(t);
    out.truth.device_to_enu.push_back(q);
    out.truth.moving.push_back(e > 0.0);
    out.truth.lines.push_back(i + 2);
  }
  return out;
}

}  // namespace divenav::test
