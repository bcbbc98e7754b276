#pragma once
// Strapdown integration of the rotation (seed eq. 1, §4.3): the orientation follows the body
// rates, dC/dt = C·[ω]×. Two one-step schemes, both exact when ω is constant over the step:
//  - Woodman's rotation-matrix update (Woodman 2007, "An introduction to inertial navigation",
//    §6.1): C(t+δt) = C(t)·(I + (sin σ/σ)·B + ((1 − cos σ)/σ²)·B²), B = [ω δt]×, σ = |ω δt|;
//  - the quaternion update of seed Appendix B: q(t+δt) = q(t) ⊗ exp(ω δt / 2), renormalised.
// They are first-order in δt when the rate varies within the step and the step uses one rate
// sample (the "rectangular rule"); taking the mean of the two end samples makes them second
// order. tests/core/attitude_strapdown_test.cpp fits both orders.
#include <Eigen/Geometry>
#include <vector>

#include "math/sample_timing.hpp"

namespace divenav {

// Woodman's update of a device -> ENU rotation matrix by the body rate `rate_radps` held for
// `dt_s`. The small-angle branch uses the series of the two coefficients.
[[nodiscard]] Eigen::Matrix3d woodman_rotation_update(const Eigen::Matrix3d& device_to_enu,
                                                      const Eigen::Vector3d& rate_radps,
                                                      double dt_s);

// The quaternion update with the exact exponential of the step's rotation vector.
[[nodiscard]] Eigen::Quaterniond quaternion_exponential_update(
    const Eigen::Quaterniond& device_to_enu, const Eigen::Vector3d& rate_radps, double dt_s);

enum class StrapdownScheme { rotation_matrix, quaternion };

// What a rate sample stands for decides the rate a step from row i-1 to row i uses
// (math/sample_timing.hpp): an interval mean is the sample of row i (what a real-time filter
// has; the convention of Madgwick, Mahony and VQF), an instantaneous sample the mean of rows i-1
// and i. With `coning` the quaternion scheme adds the two-sample coning term (h²/12 ω₀ × ω₁,
// rotation_increment): the position experiments' strapdown (seed §4.3) uses it; the attitude
// methods do not (it assumes a smoothly varying rate and costs 0.03° on BROAD's strapdown).
struct RotationStrapdownSettings {
  StrapdownScheme scheme = StrapdownScheme::quaternion;
  SampleTiming timing = SampleTiming::interval_mean;
  bool coning = false;
};

// Integrates the rates row by row from `initial` (the orientation at row 0). `rate_radps` must
// not hold NaN (hold missing samples before, see held_rates). Output[i] is the orientation at
// row i. The rotation-matrix scheme is re-orthonormalised every step (one Newton step of the
// polar decomposition, which leaves an orthonormal matrix unchanged).
[[nodiscard]] std::vector<Eigen::Quaterniond> integrate_rates(
    const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& rate_radps,
    const Eigen::Quaterniond& initial, const RotationStrapdownSettings& settings = {});

// A copy of `rate_radps` in which each NaN sample repeats the previous present one (a
// multi-rate log's empty gyro cells: zero-order hold); leading NaN take the first present sample,
// and an all-NaN series becomes zero.
[[nodiscard]] std::vector<Eigen::Vector3d> held_rates(
    const std::vector<Eigen::Vector3d>& rate_radps);

}  // namespace divenav
