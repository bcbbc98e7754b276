#pragma once
// The seed's Figure 10 experiment (§4.3.4): strapdown integration of the circular motion with
// perfect sensors at several steps, and the order of convergence of each scheme measured from
// the errors (least-squares slope of log error against log step).
#include <vector>

#include "eval/circular_motion.hpp"
#include "position/strapdown_integrator.hpp"

namespace divenav {

struct ConvergenceSample {
  double step_s = 0.0;
  double position_error_m = 0.0;    // largest |X − X_true| over the run
  double velocity_error_mps = 0.0;  // largest |U − U_true| over the run
};

struct SchemeConvergence {
  IntegrationScheme scheme = IntegrationScheme::first_order;
  std::vector<ConvergenceSample> samples;
  double position_order = 0.0;  // fitted p in error ≈ C h^p
  double velocity_order = 0.0;
};

// Attitude from the gyro (exact here: the rate is constant), gravity from the site latitude in
// `settings`; the perfect accelerometer uses the same normal gravity, so the error is the scheme's.
[[nodiscard]] StrapdownTrack integrate_circle(const CircularMotion& motion, double step_s,
                                              double duration_s, const StrapdownSettings& settings);

[[nodiscard]] SchemeConvergence measure_convergence(const CircularMotion& motion,
                                                    const std::vector<double>& steps_s,
                                                    double duration_s,
                                                    const StrapdownSettings& settings);

// Least-squares slope of log(error) against log(step); needs two or more positive pairs.
[[nodiscard]] double fitted_order(const std::vector<double>& steps,
                                  const std::vector<double>& errors);

}  // namespace divenav
