#pragma once
// The drift of a device's own dead-reckoned route (a dive computer's compass route, a scooter
// console's), corrected by the position fixes the dive has, with an honest covariance per point.
//
// Model (docs/formats.md, "Correcting a device's route"): the true horizontal position is
//   p(t) = o + (I + κI + δJ) r(t) + w(s(t))
// where r is the device's route (metres from its start), o the start's position, κ the route's
// scale error, δ its heading bias (J the 90° rotation), and w a random walk in the distance s
// travelled (the compass's wandering error, variance q per metre). A fix taken at the surface
// after the route ends adds the diver's surface drift v·Δt. Everything is Gaussian and linear in
// the unknowns, so conditioning on the fixes is exact (Gaussian-process regression with a handful
// of observations). The drift variances (scale, heading, walk) are multiplied by λ, the posterior
// mean given the fixes' marginal likelihood under a weak inverse-gamma prior of mean 1, so a
// route whose fixes disagree with the prior widens (or narrows) its own ellipses.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace divenav {

// Priors of the route's errors. Not tuned on any file: the values are what a compass-based
// route of a recreational device can be expected to hold (docs/formats.md says why each).
struct RouteDriftPrior {
  double heading_bias_sigma_deg = 5.0;    // residual compass bias after the device's calibration
  double scale_sigma = 0.10;              // speed/odometry scale error (1σ, fraction)
  double walk_m2_per_m = 0.05;            // wandering heading error: variance per metre travelled
  double surface_drift_sigma_mps = 0.15;  // a floating diver's drift before a late fix
  double fix_sigma_m = 3.0;               // 1σ per axis of a GPS fix
  double start_unknown_sigma_m = 1.0e4;   // the start's position when no fix gives it
  double innovation_gate = 25.0;  // chi-square (2 dof) above which a fix is dropped (p ≈ 4e-6)
};

// One observation of the diver's horizontal position, in the local frame of the result.
struct RouteFix {
  double t_s = 0.0;
  Eigen::Vector2d en_m = Eigen::Vector2d::Zero();  // east, north
  // false: the fix measures the position relative to the route's start (a scooter's re-fix jump
  // is the drift accumulated since its start), true: in the local geographic frame.
  bool absolute = true;
};

struct RouteDriftResult {
  std::vector<Eigen::Vector2d> en_m;    // corrected position per route point
  std::vector<Eigen::Matrix2d> cov_m2;  // its covariance (east, north)
  double drift_scale =
      1.0;  // λ: the prior's drift variances × λ were used (1 when fixes can't tell)
  double closure_m = 0.0;  // |last fix − the route's prediction|, NaN without fixes
  int fixes_used = 0;
  std::vector<std::string> notes;  // fixes dropped by the innovation gate, with their time
};

// `t_s` and `route_en_m` are the route's points (same size, time increasing). With an absolute
// fix the frame is the fixes' (an entry fix is one at the route's start) and the start's position
// is an unknown; without one the frame is the route's own start, known exactly. Without any fix
// the route is returned as it is, its covariance growing from zero at the start.
[[nodiscard]] RouteDriftResult correct_route_drift(const std::vector<double>& t_s,
                                                   const std::vector<Eigen::Vector2d>& route_en_m,
                                                   const std::vector<RouteFix>& fixes,
                                                   const RouteDriftPrior& prior = {});

}  // namespace divenav
