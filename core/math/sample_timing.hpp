#pragma once
// What an inertial reading at time t_k stands for, which decides how a strapdown step over
// (t_{k-1}, t_k] uses it. MEMS IMUs decimate an oversampled signal through a digital low-pass:
// the output is close to the mean over the preceding interval (an "integrating" IMU giving Δθ/h
// and Δv/h). Synthetic sensors usually give instantaneous values instead. Using the wrong one
// shifts the attitude by half a sample against the specific force: ω h/2 · g of false
// acceleration, 0.1 m/s² at the 10 rad/s of a foot's swing at 400 Hz.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string_view>

namespace divenav {

enum class SampleTiming {
  interval_mean,  // reading at t_k = mean over (t_{k-1}, t_k]  (real MEMS IMUs; the default)
  instantaneous,  // reading at t_k = value at t_k               (exact simulators)
};

[[nodiscard]] std::string_view sample_timing_name(SampleTiming timing);
// "interval-mean" / "instantaneous"; std::invalid_argument otherwise.
[[nodiscard]] SampleTiming parse_sample_timing(std::string_view text);

// The body rotation over one interval of `dt_s` from the rate readings at its start and end,
// to second order: interval means give Δθ = ω₁h plus the two-sample coning term
// (ω₀ × ω₁)h²/12; instantaneous rates give Δθ = (ω₀ + ω₁)h/2 + (ω₀ × ω₁)h²/12 (Savage,
// "Strapdown inertial navigation integration algorithm design", JGCD 21(1), 1998).
[[nodiscard]] Eigen::Quaterniond rotation_increment(const Eigen::Vector3d& rate_start_radps,
                                                    const Eigen::Vector3d& rate_end_radps,
                                                    double dt_s, SampleTiming timing);

// The mean world-frame specific force over the interval, given the attitude at its start and
// end and the specific-force readings at both ends: interval means rotate the end reading by
// the mid-interval attitude, instantaneous readings take the trapezoid of C·f.
[[nodiscard]] Eigen::Vector3d mean_world_force(const Eigen::Quaterniond& attitude_start,
                                               const Eigen::Quaterniond& attitude_end,
                                               const Eigen::Vector3d& force_start_mps2,
                                               const Eigen::Vector3d& force_end_mps2,
                                               SampleTiming timing);

}  // namespace divenav
