#include "position/route_drift.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "math/rotation.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What one position (a route point, or a fix) depends on in the model of the header.
struct Observable {
  Eigen::Vector2d route_m;  // r(t)
  double path_m = 0.0;      // s(t), horizontal distance travelled along the route
  double surface_s = 0.0;   // time floated at the surface before (or after) the route
  bool with_origin = true;  // false: relative to the route's start
};

struct Hyper {
  double origin_var_m2 = 0.0;
  double scale_var = 0.0;
  double heading_var_rad2 = 0.0;
  double walk_m2_per_m = 0.0;
  double drift_scale = 1.0;  // multiplies the scale, heading and walk variances (learnt)
  double surface_var_m2_s2 = 0.0;
  double fix_var_m2 = 0.0;
};

Eigen::Vector2d perpendicular(const Eigen::Vector2d& v) {
  return {-v.y(), v.x()};
}

// Prior covariance of the errors of two positions: the terms of p − r in the header's model.
Eigen::Matrix2d kernel(const Observable& a, const Observable& b, const Hyper& h) {
  const Eigen::Matrix2d drift =
      h.walk_m2_per_m * std::min(a.path_m, b.path_m) * Eigen::Matrix2d::Identity() +
      h.scale_var * a.route_m * b.route_m.transpose() +
      h.heading_var_rad2 * perpendicular(a.route_m) * perpendicular(b.route_m).transpose();
  double isotropic = h.surface_var_m2_s2 * a.surface_s * b.surface_s;
  if (a.with_origin && b.with_origin) isotropic += h.origin_var_m2;
  return h.drift_scale * drift + isotropic * Eigen::Matrix2d::Identity();
}

// The route at time t (held at its ends, where the rest is surface drift).
Observable observable_at(const std::vector<double>& t_s, const std::vector<Eigen::Vector2d>& r,
                         const std::vector<double>& path_m, const RouteFix& fix) {
  Observable o;
  o.with_origin = fix.absolute;
  if (fix.t_s <= t_s.front()) {
    o.route_m = r.front();
    o.surface_s = t_s.front() - fix.t_s;
    return o;
  }
  if (fix.t_s >= t_s.back()) {
    o.route_m = r.back();
    o.path_m = path_m.back();
    o.surface_s = fix.t_s - t_s.back();
    return o;
  }
  const auto upper = std::upper_bound(t_s.begin(), t_s.end(), fix.t_s);
  const std::size_t j = static_cast<std::size_t>(upper - t_s.begin());
  const double span = t_s[j] - t_s[j - 1];
  const double w = span > 0.0 ? (fix.t_s - t_s[j - 1]) / span : 0.0;
  o.route_m = (1.0 - w) * r[j - 1] + w * r[j];
  o.path_m = (1.0 - w) * path_m[j - 1] + w * path_m[j];
  return o;
}

std::vector<double> path_lengths(const std::vector<Eigen::Vector2d>& r) {
  std::vector<double> s(r.size(), 0.0);
  for (std::size_t i = 1; i < r.size(); ++i) s[i] = s[i - 1] + (r[i] - r[i - 1]).norm();
  return s;
}

// The fixes' joint covariance (prior + measurement noise) and their innovations z − r.
struct FixSystem {
  std::vector<Observable> at;
  Eigen::VectorXd innovation;
};

Eigen::MatrixXd fix_covariance(const FixSystem& f, const Hyper& h) {
  const auto m = static_cast<Eigen::Index>(f.at.size());
  Eigen::MatrixXd s(2 * m, 2 * m);
  for (Eigen::Index a = 0; a < m; ++a) {
    for (Eigen::Index b = 0; b <= a; ++b) {
      const Eigen::Matrix2d k = kernel(f.at[a], f.at[b], h);
      s.block<2, 2>(2 * a, 2 * b) = k;
      s.block<2, 2>(2 * b, 2 * a) = k.transpose();
    }
    s.block<2, 2>(2 * a, 2 * a) += h.fix_var_m2 * Eigen::Matrix2d::Identity();
  }
  return s;
}

// log p(innovations | λ) up to a constant, plus the log of an inverse-gamma(2, 1) prior on the
// drift scale λ (mean 1: the prior's variances as they are).
double log_posterior_of_scale(const FixSystem& f, Hyper h, double scale) {
  h.drift_scale = scale;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(fix_covariance(f, h));
  const double quadratic = f.innovation.dot(ldlt.solve(f.innovation));
  const double log_det = ldlt.vectorD().array().log().sum();
  constexpr double kShape = 2.0;
  return -0.5 * (quadratic + log_det) - (kShape + 1.0) * std::log(scale) - 1.0 / scale;
}

// The posterior mean of λ over a log grid (0.03 .. 300, 12 steps per decade). The mean, not the
// mode: with a single closure the mode sits well below the truth and the ellipses shrink.
double fitted_drift_scale(const FixSystem& f, const Hyper& h) {
  std::vector<double> scale(49);
  std::vector<double> log_weight(scale.size());
  for (std::size_t i = 0; i < scale.size(); ++i) {
    scale[i] = std::pow(10.0, -1.5 + static_cast<double>(i) / 12.0);
    // + log λ: the grid is uniform in log λ, the density is in λ.
    log_weight[i] = log_posterior_of_scale(f, h, scale[i]) + std::log(scale[i]);
  }
  const double top = *std::max_element(log_weight.begin(), log_weight.end());
  double sum = 0.0;
  double weighted = 0.0;
  for (std::size_t i = 0; i < scale.size(); ++i) {
    const double w = std::exp(log_weight[i] - top);
    sum += w;
    weighted += w * scale[i];
  }
  return weighted / sum;
}

// Fixes in time order, each tested against the ones accepted before it (chi-square, 2 dof);
// the test uses drift variances ten times the prior's so only gross outliers (a wrong fix) go.
FixSystem gated_fixes(const std::vector<double>& t_s, const std::vector<Eigen::Vector2d>& r,
                      const std::vector<double>& path_m, std::vector<RouteFix> fixes, Hyper h,
                      double gate, RouteDriftResult& result) {
  std::sort(fixes.begin(), fixes.end(),
            [](const RouteFix& a, const RouteFix& b) { return a.t_s < b.t_s; });
  h.drift_scale = 10.0;
  FixSystem accepted;
  for (const RouteFix& fix : fixes) {
    const Observable at = observable_at(t_s, r, path_m, fix);
    Eigen::Vector2d innovation = fix.en_m - at.route_m;
    Eigen::Matrix2d predicted = kernel(at, at, h) + h.fix_var_m2 * Eigen::Matrix2d::Identity();
    if (!accepted.at.empty()) {
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(fix_covariance(accepted, h));
      Eigen::MatrixXd cross(2, 2 * accepted.at.size());
      for (std::size_t k = 0; k < accepted.at.size(); ++k)
        cross.block<2, 2>(0, 2 * static_cast<Eigen::Index>(k)) = kernel(at, accepted.at[k], h);
      innovation -= cross * ldlt.solve(accepted.innovation);
      predicted -= cross * ldlt.solve(cross.transpose());
    }
    const double chi2 = innovation.dot(predicted.ldlt().solve(innovation));
    result.closure_m = innovation.norm();
    if (chi2 > gate) {
      char note[160];
      std::snprintf(note, sizeof note,
                    "the fix at t = %.1f s lies %.0f m from where the route and the other fixes "
                    "put the diver (chi-square %.0f): not used",
                    fix.t_s, innovation.norm(), chi2);
      result.notes.emplace_back(note);
      continue;
    }
    accepted.at.push_back(at);
    const Eigen::Index size = accepted.innovation.size();
    accepted.innovation.conservativeResize(size + 2);
    accepted.innovation.segment<2>(size) = fix.en_m - at.route_m;
  }
  return accepted;
}

}  // namespace

RouteDriftResult correct_route_drift(const std::vector<double>& t_s,
                                     const std::vector<Eigen::Vector2d>& route_en_m,
                                     const std::vector<RouteFix>& fixes,
                                     const RouteDriftPrior& prior) {
  RouteDriftResult result;
  result.closure_m = kNaN;
  if (route_en_m.empty()) return result;
  const std::vector<double> path_m = path_lengths(route_en_m);
  const bool any_absolute =
      std::any_of(fixes.begin(), fixes.end(), [](const RouteFix& f) { return f.absolute; });
  Hyper h;
  h.origin_var_m2 = any_absolute ? prior.start_unknown_sigma_m * prior.start_unknown_sigma_m : 0.0;
  h.scale_var = prior.scale_sigma * prior.scale_sigma;
  h.heading_var_rad2 = std::pow(deg_to_rad(prior.heading_bias_sigma_deg), 2);
  h.walk_m2_per_m = prior.walk_m2_per_m;
  h.surface_var_m2_s2 = prior.surface_drift_sigma_mps * prior.surface_drift_sigma_mps;
  h.fix_var_m2 = prior.fix_sigma_m * prior.fix_sigma_m;

  const FixSystem f = gated_fixes(t_s, route_en_m, path_m, fixes, h, prior.innovation_gate, result);
  result.fixes_used = static_cast<int>(f.at.size());
  // The drift's size is learnt only when the fixes constrain more than the start's position.
  const int constraining = result.fixes_used - (any_absolute ? 1 : 0);
  if (constraining >= 1) h.drift_scale = fitted_drift_scale(f, h);
  result.drift_scale = h.drift_scale;

  const std::size_t n = route_en_m.size();
  result.en_m.resize(n);
  result.cov_m2.resize(n);
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  Eigen::VectorXd weights;
  if (!f.at.empty()) {
    ldlt.compute(fix_covariance(f, h));
    weights = ldlt.solve(f.innovation);
  }
  Eigen::MatrixXd cross(2, 2 * f.at.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Observable at{route_en_m[i], path_m[i], 0.0, true};
    Eigen::Matrix2d cov = kernel(at, at, h);
    result.en_m[i] = route_en_m[i];
    if (!f.at.empty()) {
      for (std::size_t k = 0; k < f.at.size(); ++k)
        cross.block<2, 2>(0, 2 * static_cast<Eigen::Index>(k)) = kernel(at, f.at[k], h);
      result.en_m[i] += cross * weights;
      cov -= cross * ldlt.solve(cross.transpose());
    }
    result.cov_m2[i] = 0.5 * (cov + cov.transpose());
  }
  return result;
}

}  // namespace divenav
