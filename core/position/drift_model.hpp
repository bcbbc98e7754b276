#pragma once
// Closed-form error growth of unaided inertial dead reckoning, for the dive planner's error
// budget. Accelerometer white noise (seed §4.2 and Appendix A), the gravity leak of an unaided
// tilt random walk (seed §4.1, Figure 9), and — extending what the seed left open (§4.2.4) —
// gyro noise and bias turned into heading error and, at swimming speed v, into position error.
// Every formula here is checked against a Monte Carlo (eval/drift_monte_carlo.hpp).
#include <cstddef>

namespace divenav {

// --- Accelerometer white noise of density ε (m s⁻² Hz⁻½), integrated twice per axis.
// σ(t) = ε t^{3/2} / √3 (seed App. A, continuous limit).
[[nodiscard]] double position_sigma_from_accel_noise_m(double noise_density_mps2_per_sqrt_hz,
                                                       double t_s);
// The exact finite sum behind it, for `steps` steps of `step_s` with Woodman's scheme:
// X_N = h² Σ_k (N−k+1) a_k with Var a_k = ε²/h, so σ² = ε² h³ N(N+1)(2N+1)/6 → ε² t³/3.
[[nodiscard]] double position_sigma_from_accel_noise_discrete_m(
    double noise_density_mps2_per_sqrt_hz, double step_s, std::size_t steps);
// In 3-D the error magnitude is chi-distributed with 3 degrees of freedom and scale σ(t):
// mean 2√(2/(3π)) ε t^{3/2}, standard deviation √(1 − 8/(3π)) ε t^{3/2}.
[[nodiscard]] double position_error_mean_3d_m(double noise_density_mps2_per_sqrt_hz, double t_s);
[[nodiscard]] double position_error_std_3d_m(double noise_density_mps2_per_sqrt_hz, double t_s);
// Radius holding `probability` of a 2-D isotropic Gaussian with per-axis σ (Rayleigh quantile
// σ √(−2 ln(1−p)); 2.448 σ for 95 %), for horizontal error circles.
[[nodiscard]] double horizontal_radius_m(double sigma_per_axis_m, double probability);

// --- Unaided tilt: gyro white noise makes the tilt a random walk, and gravity leaks into the
// horizontal: per horizontal axis σ(t) = g · N_g · t^{5/2} / √20 (N_g in rad s⁻¹ Hz⁻½).
[[nodiscard]] double position_sigma_from_tilt_walk_m(double gravity_mps2,
                                                     double gyro_noise_radps_per_sqrt_hz,
                                                     double t_s);

// --- Heading from an integrated gyro (no magnetometer), seed §4.2.4 extended.
struct GyroErrorModel {
  // White rate noise density = angle random walk, in °/s/√Hz (same as °/√s; a datasheet's
  // °/√h divided by 60).
  double arw_dps_per_sqrt_hz = 0.0;
  double bias_sigma_dps = 0.0;  // residual constant bias after calibration, 1σ (°/s)
  // Rate random walk (slow bias wander), °/s per √s; 0 leaves it out.
  double bias_walk_dps_per_sqrt_s = 0.0;
};

// Heading error ψ(t) = N W(t) + b t + K ∫W: Var ψ = N² t + σ_b² t² + K² t³/3.
[[nodiscard]] double heading_variance_rad2(const GyroErrorModel& gyro, double t_s);
// Cov(ψ(s), ψ(u)) = N² min + σ_b² s u + K² min²(3 max − min)/6.
[[nodiscard]] double heading_covariance_rad2(const GyroErrorModel& gyro, double s_s, double u_s);
[[nodiscard]] double heading_sigma_deg(const GyroErrorModel& gyro, double t_s);
// Convenience form of the above with no bias wander.
[[nodiscard]] double heading_sigma_from_gyro_deg(double arw_dps_per_sqrt_hz, double bias_sigma_dps,
                                                 double t_s);

// Position error of a diver swimming straight at `speed_mps` whose track is dead-reckoned with
// that heading: error = v ∫ (cos ψ − 1, sin ψ) ds (along, across). Exact for Gaussian ψ of any
// size (E sin a sin b = e^{−(Var a+Var b)/2} sinh Cov(a,b), likewise for cos), by Gauss-Legendre
// quadrature over the square [0,t]².
struct HeadingPositionError {
  double cross_track_sigma_m = 0.0;
  double along_track_mean_m = 0.0;  // ≤ 0: the dead-reckoned track falls short on average
  double along_track_sigma_m = 0.0;
  double horizontal_rms_m = 0.0;  // √(E|error|²)
};
[[nodiscard]] HeadingPositionError position_error_from_heading(double speed_mps,
                                                               const GyroErrorModel& gyro,
                                                               double t_s);
[[nodiscard]] double cross_track_sigma_m(double speed_mps, const GyroErrorModel& gyro, double t_s);
// Small-angle closed form: v √(N² t³/3 + σ_b² t⁴/4 + K² t⁵/20); valid while heading σ ≪ 1 rad.
[[nodiscard]] double cross_track_sigma_small_angle_m(double speed_mps, const GyroErrorModel& gyro,
                                                     double t_s);

}  // namespace divenav
