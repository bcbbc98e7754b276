#pragma once
// How far off the diver will be at each turn point and at the end of a compass-and-kick-count
// route, as a 95 % ellipse. The model (docs/planner.md): on leg j the diver holds the planned
// heading with an error ψ_j = b + w_j — b the compass's own error, common to every leg (what the
// device's calibration leaves, `divenav calibrate`), w_j the diver's steering error, new on each
// leg — and counts the planned kicks, whose length is off by a relative ε_j (the diver profile's
// stride spread), for the planned time; the current differs from the planned one by a constant
// δu (σ per axis). The water displacement of leg j is v t_j (1 + ε_j) (sin, cos)(steer_j + ψ_j)
// and the current adds (u + δu) t_j.
//
// Mean and covariance are exact for Gaussian ψ of any size, with the identities the drift theory
// uses (position/drift_model.hpp, seed §4.2.4 extended): E cos X = e^{−Var X/2} cos E X, applied
// to α_i ± α_j. A Monte Carlo of the same model checks them (navigation_error_budget_test.cpp).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "plan/navigation_leg.hpp"
#include "track/track.hpp"

namespace divenav {

struct NavUncertainty {
  double heading_bias_deg = 0.0;  // 1σ compass error shared by all legs
  double heading_leg_deg = 0.0;   // 1σ steering error, independent per leg
  double stride_relative = 0.0;  // 1σ of (true stride / planned stride − 1), independent per leg
  double current_mps = 0.0;      // 1σ per axis of the current's error, constant over the dive
};

// The position error at one turn point: its mean, covariance and 95 % ellipse (track.hpp's
// ellipse_95: chi-square with 2 degrees of freedom, major axis as a heading in 0..180).
struct TurnPointError {
  Eigen::Vector2d mean_offset_en_m = Eigen::Vector2d::Zero();  // E[position] − planned
  Eigen::Matrix2d covariance_m2 = Eigen::Matrix2d::Zero();     // east/north
  ErrorEllipse ellipse95;
};

// One ellipse per leg, at its end (the last is the route's end).
[[nodiscard]] std::vector<TurnPointError> turn_point_ellipses(const std::vector<LegSolution>& legs,
                                                              double swim_mps,
                                                              const NavUncertainty& uncertainty);

// The same model drawn `runs` times (fixed seed: repeatable): the sample mean and covariance of
// the position error at each turn point.
[[nodiscard]] std::vector<TurnPointError> turn_point_ellipses_monte_carlo(
    const std::vector<LegSolution>& legs, double swim_mps, const NavUncertainty& uncertainty,
    int runs, std::uint64_t seed);

}  // namespace divenav
