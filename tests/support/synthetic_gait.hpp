#pragma once
// A synthetic foot-mounted walk with exact sensor readings, for testing ZUPT dead reckoning
// against ground truth: rest, then strides of stance (foot flat, still) and swing (smooth
// forward step with lift, pitch and a turn), then rest. Every swing starts and ends with zero
// velocity, rate and acceleration; readings follow docs/conventions.md (+g up at rest).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "io/sensor_log.hpp"

namespace divenav::test {

struct GaitSettings {
  double rate_hz = 400.0;
  double rest_s = 3.0;  // before the first and after the last stride
  int strides = 20;
  double stance_s = 0.45;
  double swing_s = 0.65;
  double stride_m = 1.3;
  double lift_m = 0.12;
  double pitch_amplitude_deg = 35.0;  // toe-down/heel-down swing of the foot
  double turn_per_stride_deg = 18.0;  // 20 strides × 18° = one full loop
  double rise_per_stride_m = 0.0;     // climbing (stairs) when positive: height gained a stride
  Eigen::Quaterniond mounting = Eigen::Quaterniond::Identity();  // sensor on the foot
  double gravity_mps2 = 9.80619920;                              // normal gravity at 45° (WGS84)
  // White noise added to the readings (densities) and constant biases.
  double accel_noise_density_mps2_per_sqrt_hz = 0.0;
  double gyro_noise_density_radps_per_sqrt_hz = 0.0;
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  // A world-frame acceleration error present only while the foot swings (what vibration and
  // scale effects at 5 g do to a real foot-mounted IMU), added to the specific force.
  Eigen::Vector3d swing_acceleration_error_mps2 = Eigen::Vector3d::Zero();
  // Amplitude A of an error A sin(2πτ) over each swing (τ its phase): it leaves no velocity error
  // at heel strike, so a ZUPT cannot see it, but moves the foot by A T²/2π a swing of T seconds.
  Eigen::Vector3d swing_acceleration_wave_mps2 = Eigen::Vector3d::Zero();
  std::uint64_t seed = 1;
};

struct SyntheticGait {
  SensorLog log;
  std::vector<Eigen::Vector3d> position_m;        // truth, ENU, start at the origin
  std::vector<Eigen::Quaterniond> device_to_enu;  // truth attitude of the sensor
  std::vector<bool> swing;                        // truth: the foot moves
};

[[nodiscard]] SyntheticGait make_synthetic_gait(const GaitSettings& settings = {});

}  // namespace divenav::test
