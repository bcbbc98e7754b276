#include "support/synthetic_gait.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "math/rotation.hpp"

namespace divenav::test {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Foot state at one instant: truth position, world acceleration, attitude, body rate.
struct FootState {
  Eigen::Vector3d position_m;
  Eigen::Vector3d acceleration_mps2;
  double heading_rad;  // yaw from east, counter-clockwise
  double pitch_rad;
  double heading_rate_radps;
  double pitch_rate_radps;
  double swing_phase = 0.0;  // τ in [0, 1) through a swing; 0 at rest
};

// Smooth step s(τ) = τ − sin(2πτ)/2π: s' and s'' vanish at both ends.
double step(double tau) {
  return tau - std::sin(kTwoPi * tau) / kTwoPi;
}
double step_rate(double tau) {
  return 1.0 - std::cos(kTwoPi * tau);
}
double step_acceleration(double tau) {
  return kTwoPi * std::sin(kTwoPi * tau);
}

FootState swing_state(const GaitSettings& g, const Eigen::Vector3d& start, double yaw0,
                      double tau) {
  const double turn = deg_to_rad(g.turn_per_stride_deg);
  const double yaw = yaw0 + turn * step(tau);
  const double yaw_rate = turn * step_rate(tau) / g.swing_s;
  const double yaw_acc = turn * step_acceleration(tau) / (g.swing_s * g.swing_s);
  // Forward along the current yaw: x(τ) = L ∫ ŷ(yaw) s' dτ; done by the caller's integration
  // is awkward, so the swing goes along the stride's mean direction instead.
  const double mean_yaw = yaw0 + 0.5 * turn;
  const Eigen::Vector3d direction(std::cos(mean_yaw), std::sin(mean_yaw), 0.0);
  // Lift H sin⁴(πτ): zero velocity and acceleration at toe-off and heel strike (a jump in the
  // acceleration would be a sensor reading no real foot produces).
  const double sn = std::sin(0.5 * kTwoPi * tau), cs = std::cos(0.5 * kTwoPi * tau);
  const double lift = g.lift_m * sn * sn * sn * sn;
  const double lift_acc = g.lift_m * 0.25 * kTwoPi * kTwoPi *
                          (12.0 * sn * sn * cs * cs - 4.0 * sn * sn * sn * sn) /
                          (g.swing_s * g.swing_s);
  FootState s;
  s.swing_phase = tau;
  const double rise = g.rise_per_stride_m * step(tau);
  const double rise_acc = g.rise_per_stride_m * step_acceleration(tau) / (g.swing_s * g.swing_s);
  s.position_m = start + g.stride_m * step(tau) * direction + Eigen::Vector3d(0, 0, lift + rise);
  s.acceleration_mps2 = g.stride_m * step_acceleration(tau) / (g.swing_s * g.swing_s) * direction +
                        Eigen::Vector3d(0, 0, lift_acc + rise_acc);
  (void)yaw_acc;
  const double amplitude = deg_to_rad(g.pitch_amplitude_deg);
  s.heading_rad = yaw;
  s.heading_rate_radps = yaw_rate;
  s.pitch_rad = amplitude * std::sin(kTwoPi * tau) * std::sin(0.5 * kTwoPi * tau);
  s.pitch_rate_radps = amplitude * kTwoPi / g.swing_s *
                       (std::cos(kTwoPi * tau) * std::sin(0.5 * kTwoPi * tau) +
                        0.5 * std::sin(kTwoPi * tau) * std::cos(0.5 * kTwoPi * tau));
  return s;
}

FootState rest_state(const Eigen::Vector3d& position, double yaw) {
  return {position, Eigen::Vector3d::Zero(), yaw, 0.0, 0.0, 0.0};
}

// Attitude R = Rz(yaw) Ry(−pitch) · mounting; body rate Ry(pitch) ẏaw ẑ − ṗitch ŷ, seen by the
// mounted sensor through the mounting rotation.
void add_sample(const GaitSettings& g, const FootState& s, double t, bool swinging,
                std::mt19937_64& random, SyntheticGait& out) {
  const Eigen::Quaterniond body(Eigen::AngleAxisd(s.heading_rad, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(-s.pitch_rad, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond sensor = body * g.mounting;
  const Eigen::Vector3d body_rate = Eigen::AngleAxisd(s.pitch_rad, Eigen::Vector3d::UnitY()) *
                                        Eigen::Vector3d(0, 0, s.heading_rate_radps) -
                                    s.pitch_rate_radps * Eigen::Vector3d::UnitY();
  std::normal_distribution<double> unit(0.0, 1.0);
  const double accel_sigma = g.accel_noise_density_mps2_per_sqrt_hz * std::sqrt(g.rate_hz);
  const double gyro_sigma = g.gyro_noise_density_radps_per_sqrt_hz * std::sqrt(g.rate_hz);
  const Eigen::Vector3d error =
      swinging ? Eigen::Vector3d(g.swing_acceleration_error_mps2 +
                                 std::sin(kTwoPi * s.swing_phase) * g.swing_acceleration_wave_mps2)
               : Eigen::Vector3d::Zero();
  Eigen::Vector3d force =
      sensor.conjugate() * (s.acceleration_mps2 + error + Eigen::Vector3d(0, 0, g.gravity_mps2));
  Eigen::Vector3d rate = g.mounting.conjugate() * body_rate;
  for (int a = 0; a < 3; ++a) {
    force[a] += g.accel_bias_mps2[a] + accel_sigma * unit(random);
    rate[a] += g.gyro_bias_radps[a] + gyro_sigma * unit(random);
  }
  out.log.t_s.push_back(t);
  out.log.accel_mps2.push_back(force);
  out.log.gyro_radps.push_back(rate);
  out.position_m.push_back(s.position_m);
  out.device_to_enu.push_back(sensor);
}

}  // namespace

SyntheticGait make_synthetic_gait(const GaitSettings& g) {
  SyntheticGait out;
  out.log.source = "synthetic-gait";
  std::mt19937_64 random(g.seed);
  const double h = 1.0 / g.rate_hz;
  long k = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  auto hold = [&](double seconds) {
    for (const long end = k + std::lround(seconds * g.rate_hz); k < end; ++k) {
      add_sample(g, rest_state(position, yaw), k * h, false, random, out);
      out.swing.push_back(false);
    }
  };
  hold(g.rest_s);
  for (int stride = 0; stride < g.strides; ++stride) {
    const long samples = std::lround(g.swing_s * g.rate_hz);
    for (long j = 0; j < samples; ++j, ++k) {
      add_sample(g, swing_state(g, position, yaw, static_cast<double>(j) / samples), k * h, true,
                 random, out);
      out.swing.push_back(true);
    }
    position = swing_state(g, position, yaw, 1.0).position_m;
    yaw += deg_to_rad(g.turn_per_stride_deg);
    hold(stride + 1 < g.strides ? g.stance_s : g.rest_s);
  }
  return out;
}

}  // namespace divenav::test
