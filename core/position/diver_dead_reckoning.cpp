#include "position/diver_dead_reckoning.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "math/rotation.hpp"
#include "position/covariance_health.hpp"

namespace divenav {
namespace {

constexpr int kStates = 7;
using State = Eigen::Matrix<double, kStates, 1>;
using Covariance = Eigen::Matrix<double, kStates, kStates>;
// kBias: the attitude's slowly varying heading error; kMount: the device's constant yaw in its
// housing against the swim direction (the motion's estimate is its prior). Only their sum turns
// the track, but one decays over the dive and the other does not.
enum : int {
  kEast = 0,
  kNorth = 1,
  kCurrentEast = 2,
  kCurrentNorth = 3,
  kStride = 4,
  kBias = 5,
  kMount = 6
};
constexpr double kUnknownPositionSigma_m = 1e4;
constexpr double kFixChiSquare99 = 9.21;  // χ² with 2 degrees of freedom, 99 %

// One filter step's inputs: the stride-free displacement integral over the epoch.
struct Epoch {
  std::size_t row = 0;  // the row at which the epoch's state is defined
  double t_s = 0.0;
  double dt_s = 0.0;                                             // from the previous epoch
  Eigen::Vector2d direction_integral = Eigen::Vector2d::Zero();  // Σ g (sin ψ, cos ψ) dt [m/m]
  // Where the heading is unknown the direction of a whole run of rows is one unknown: a run of
  // D (m/m) adds D²/2 per axis, spread over its epochs as the increments of D²/2 [(m/m)²].
  double undirected_variance = 0.0;
  double gap_s = 0.0;                  // time spent in gaps of the samples
  double heading_variance_rad2 = 0.0;  // the attitude's largest over the epoch's rows
  double extra_bias_variance_rad2 =
      0.0;  // its rise above the bias model's (added_heading_variance)
};

// What the rows held that the filter could not use as given, for the warnings.
struct InputAudit {
  std::size_t bad_speed_rows = 0;   // speed per stride NaN, infinite or negative: taken as 0
  std::size_t undirected_rows = 0;  // moving with no heading: distance known, direction not
  std::size_t backward_steps = 0;   // time going backwards: the step is taken as 0
  std::size_t gaps = 0;
  double longest_gap_s = 0.0;
  double first_gap_t_s = 0.0;
};

// R(b) turns a direction clockwise by the heading bias b (rad), as heading + b does.
Eigen::Matrix2d bias_rotation(double b) {
  Eigen::Matrix2d r;
  r << std::cos(b), std::sin(b), -std::sin(b), std::cos(b);
  return r;
}
Eigen::Matrix2d bias_rotation_derivative(double b) {
  Eigen::Matrix2d r;
  r << -std::sin(b), std::cos(b), -std::cos(b), -std::sin(b);
  return r;
}

Eigen::Vector2d unit_direction(double heading) {
  const double rad = deg_to_rad(heading);
  return {std::sin(rad), std::cos(rad)};
}

// Per row: g·(sin ψ, cos ψ)·dt, the stride-free displacement, and g·dt where the heading is
// unknown (the distance is known, its direction is not: the filter widens, it does not stop).
struct RowMotion {
  std::vector<Eigen::Vector2d> displacement;
  std::vector<double> undirected;
  std::vector<double> dt_s;  // ≥ 0
};

double median_step_s(const std::vector<double>& t_s) {
  std::vector<double> steps;
  steps.reserve(t_s.size());
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    if (t_s[i] > t_s[i - 1]) steps.push_back(t_s[i] - t_s[i - 1]);
  }
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                   steps.end());
  return steps[steps.size() / 2];
}

RowMotion row_motion(const DeadReckoningInput& input, InputAudit& audit) {
  const std::size_t rows = input.t_s.size();
  RowMotion out{std::vector<Eigen::Vector2d>(rows, Eigen::Vector2d::Zero()),
                std::vector<double>(rows, 0.0), std::vector<double>(rows, 0.0)};
  for (std::size_t i = 1; i < rows; ++i) {
    double dt = input.t_s[i] - input.t_s[i - 1];
    if (!(dt >= 0.0)) {
      ++audit.backward_steps;
      dt = 0.0;
    }
    out.dt_s[i] = dt;
    double g = input.speed_per_stride[i];
    if (!std::isfinite(g) || g < 0.0) {
      ++audit.bad_speed_rows;
      g = 0.0;
    }
    if (g == 0.0) continue;
    if (!std::isfinite(input.heading_deg[i])) {
      ++audit.undirected_rows;
      out.undirected[i] = g * dt;
      continue;
    }
    out.displacement[i] = g * dt * unit_direction(input.heading_deg[i]);
  }
  return out;
}

// Rows summed into epochs of 1/rate_hz; a step longer than `gap_intervals` median steps is a
// gap in the samples, whose time beyond one median step is counted in the epoch's gap_s.
std::vector<Epoch> make_epochs(const DeadReckoningInput& input, const RowMotion& motion,
                               const DeadReckoningSettings& settings, InputAudit& audit) {
  const double median_s = median_step_s(input.t_s);
  const double gap_threshold_s = settings.gap_intervals * median_s;
  std::vector<Epoch> epochs{{0, input.t_s.front(), 0.0, Eigen::Vector2d::Zero()}};
  Epoch next{};
  double run = 0.0;  // the undirected run so far
  for (std::size_t i = 1; i < input.t_s.size(); ++i) {
    const double dt = motion.dt_s[i];
    next.direction_integral += motion.displacement[i];
    if (motion.undirected[i] > 0.0) {
      next.undirected_variance += 0.5 * (std::pow(run + motion.undirected[i], 2) - run * run);
      run += motion.undirected[i];
    } else if (motion.displacement[i].squaredNorm() > 0.0) {
      run = 0.0;
    }
    next.dt_s += dt;
    if (i < input.heading_sigma_deg.size() && std::isfinite(input.heading_sigma_deg[i])) {
      next.heading_variance_rad2 =
          std::max(next.heading_variance_rad2, std::pow(deg_to_rad(input.heading_sigma_deg[i]), 2));
    }
    if (median_s > 0.0 && dt > gap_threshold_s) {
      if (audit.gaps == 0) audit.first_gap_t_s = input.t_s[i - 1];
      ++audit.gaps;
      audit.longest_gap_s = std::max(audit.longest_gap_s, dt);
      next.gap_s += dt - median_s;
    }
    if (next.dt_s >= 1.0 / settings.epoch_rate_hz - 1e-9 || i + 1 == input.t_s.size()) {
      next.row = i;
      next.t_s = input.t_s[i];
      epochs.push_back(next);
      next = Epoch{};
    }
  }
  return epochs;
}

struct Model {
  const DeadReckoningSettings& settings;
  double bias_sigma_rad;
  double x_stride_m;  // the prior stride, for the size of undirected motion

  [[nodiscard]] Covariance jacobian(const State& x, const Epoch& e) const {
    Covariance f = Covariance::Identity();
    f.block<2, 2>(kEast, kCurrentEast) = e.dt_s * Eigen::Matrix2d::Identity();
    const double turn = x[kBias] + x[kMount];
    f.block<2, 1>(kEast, kStride) = bias_rotation(turn) * e.direction_integral;
    f.block<2, 1>(kEast, kBias) =
        x[kStride] * bias_rotation_derivative(turn) * e.direction_integral;
    f.block<2, 1>(kEast, kMount) = f.block<2, 1>(kEast, kBias);
    f(kBias, kBias) = std::exp(-e.dt_s / settings.heading_bias_time_constant_s);
    return f;
  }
  [[nodiscard]] State predict(const State& x, const Epoch& e) const {
    State next = x;
    next.segment<2>(kEast) +=
        x[kStride] * bias_rotation(x[kBias] + x[kMount]) * e.direction_integral +
        e.dt_s * x.segment<2>(kCurrentEast);
    next[kBias] = std::exp(-e.dt_s / settings.heading_bias_time_constant_s) * x[kBias];
    return next;
  }
  [[nodiscard]] Covariance noise(const Epoch& e) const {
    Covariance q = Covariance::Zero();
    const double v = settings.speed_noise_mps_per_rthz;
    // Moving with an unknown heading: the distance stride·∫g dt in any direction (its variance
    // per axis is half its square); a gap: a diver's speed over the missing time, unknown.
    const double gap_m = settings.gap_speed_sigma_mps * e.gap_s;
    q.block<2, 2>(kEast, kEast) =
        (v * v * e.dt_s + x_stride_m * x_stride_m * e.undirected_variance + gap_m * gap_m) *
        Eigen::Matrix2d::Identity();
    const double c = settings.current_walk_mps_per_rts;
    q.block<2, 2>(kCurrentEast, kCurrentEast) = c * c * e.dt_s * Eigen::Matrix2d::Identity();
    q(kStride, kStride) = settings.stride_walk_m_per_rts * settings.stride_walk_m_per_rts * e.dt_s;
    const double phi = std::exp(-e.dt_s / settings.heading_bias_time_constant_s);
    q(kBias, kBias) =
        bias_sigma_rad * bias_sigma_rad * (1.0 - phi * phi) + e.extra_bias_variance_rad2;
    return q;
  }
};

Eigen::Matrix<double, 2, kStates> position_rows() {
  Eigen::Matrix<double, 2, kStates> h = Eigen::Matrix<double, 2, kStates>::Zero();
  h(0, kEast) = 1.0;
  h(1, kNorth) = 1.0;
  return h;
}

Eigen::Matrix2d innovation_covariance(const Covariance& p, const LocalFix& fix) {
  return p.block<2, 2>(kEast, kEast) + fix.sigma_m * fix.sigma_m * Eigen::Matrix2d::Identity();
}

// The fix's normalised innovation squared νᵀ S⁻¹ ν: χ² with 2 degrees of freedom when the
// model and its covariance are right.
double fix_chi_square(const State& x, const Covariance& p, const LocalFix& fix) {
  const Eigen::Vector2d nu = fix.position_en_m - x.segment<2>(kEast);
  return nu.dot(innovation_covariance(p, fix).ldlt().solve(nu));
}

void update_with_fix(State& x, Covariance& p, const LocalFix& fix) {
  const Eigen::Matrix<double, 2, kStates> h = position_rows();
  const Eigen::Matrix2d s = innovation_covariance(p, fix);
  const Eigen::Matrix<double, kStates, 2> gain = p * h.transpose() * s.inverse();
  x += gain * (fix.position_en_m - h * x);
  // Joseph form keeps P symmetric and positive through large updates.
  const Covariance i_kh = Covariance::Identity() - gain * h;
  p = i_kh * p * i_kh.transpose() + gain * (fix.sigma_m * fix.sigma_m) * gain.transpose();
}

// A fix the model did not expect (issue 15: "an innovation check at each fix that widens the
// uncertainty when the model was wrong instead of snapping to the fix").
struct InconsistentFix {
  std::size_t fix = 0;
  double t_s = 0.0;
  double chi_square = 0.0;  // of the first pass
  double inflation = 1.0;   // of the process noise since the fix before
};

struct FilterPass {
  std::vector<State> filtered;
  std::vector<Covariance> filtered_cov;
  std::vector<State> predicted;  // predicted[k] = prediction of epoch k from k-1
  std::vector<Covariance> predicted_cov;
  std::vector<Covariance> transition;  // transition[k] from k-1 to k
  std::vector<double> fix_chi_square;  // per fix, against the prediction
  std::vector<std::size_t> fix_epoch;  // per fix
};

// Where the attitude's heading variance climbs above the bias model's (compass skipped), the
// bias gets the climb as process noise: its variance follows the attitude's up, and decays back
// with the bias's time constant.
void added_heading_variance(std::vector<Epoch>& epochs, double bias_sigma_rad) {
  double previous = bias_sigma_rad * bias_sigma_rad;
  for (Epoch& e : epochs) {
    e.extra_bias_variance_rad2 = std::max(0.0, e.heading_variance_rad2 - previous);
    previous = std::max(bias_sigma_rad * bias_sigma_rad, e.heading_variance_rad2);
  }
}

// Every covariance stays one; a non-finite state or covariance is an error with its time.
struct Guard {
  CovarianceHealth health;
  void keep(State& x, Covariance& p, double t_s, const char* where) {
    if (!x.allFinite() || keep_covariance(p, t_s, 0.0, health) == CovarianceState::not_finite) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "dead reckoning: non-finite state or covariance in the %s at t = %.3f s", where,
                    t_s);
      throw std::runtime_error(text);
    }
  }
};

// A fix taken before the first row or after the last (an exit fix a moment after the log
// stops: at 12.5 Hz the simulator's exit fix fell 0.1 s past the last row and, matched to no
// epoch, was dropped without a word) is used at the nearest epoch, its σ widened by a diver's
// unseen motion over the time between (the gap model's speed σ).
LocalFix fix_at_epoch(const LocalFix& fix, double epoch_t_s, double half_epoch_s,
                      const Model& model) {
  LocalFix used = fix;
  const double outside_s = std::max(0.0, std::abs(fix.t_s - epoch_t_s) - half_epoch_s);
  used.sigma_m = std::hypot(fix.sigma_m, model.settings.gap_speed_sigma_mps * outside_s);
  return used;
}

// `noise_scale[k]` multiplies epoch k's process noise (the innovation check's inflation).
FilterPass run_filter(const std::vector<Epoch>& epochs, const std::vector<LocalFix>& fixes,
                      const Model& model, const std::vector<double>& noise_scale, State x,
                      Covariance p, Guard& guard) {
  FilterPass pass;
  // One allocation each: grown by doubling, the five per-epoch vectors (a 2-hour dive at 10 Hz
  // holds 72,000 6×6 matrices in each of three) were copied and first-touched twice over.
  pass.filtered.reserve(epochs.size());
  pass.filtered_cov.reserve(epochs.size());
  pass.predicted.reserve(epochs.size());
  pass.predicted_cov.reserve(epochs.size());
  pass.transition.reserve(epochs.size());
  std::size_t next_fix = 0;
  const double half_epoch_s = 0.5 / model.settings.epoch_rate_hz;
  for (std::size_t k = 0; k < epochs.size(); ++k) {
    if (k > 0) {
      const Covariance f = model.jacobian(x, epochs[k]);
      x = model.predict(x, epochs[k]);
      p = f * p * f.transpose() + noise_scale[k] * model.noise(epochs[k]);
      guard.keep(x, p, epochs[k].t_s, "prediction");
      pass.transition.push_back(f);
    } else {
      pass.transition.push_back(Covariance::Identity());
    }
    pass.predicted.push_back(x);
    pass.predicted_cov.push_back(p);
    const bool last = k + 1 == epochs.size();
    while (next_fix < fixes.size() &&
           (last || fixes[next_fix].t_s <= epochs[k].t_s + half_epoch_s)) {
      const LocalFix fix = fix_at_epoch(fixes[next_fix], epochs[k].t_s, half_epoch_s, model);
      pass.fix_chi_square.push_back(fix_chi_square(x, p, fix));
      pass.fix_epoch.push_back(k);
      update_with_fix(x, p, fix);
      guard.keep(x, p, epochs[k].t_s, "fix update");
      ++next_fix;
    }
    pass.filtered.push_back(x);
    pass.filtered_cov.push_back(p);
  }
  return pass;
}

// Rauch–Tung–Striebel backward pass, in place on the filtered estimates. The covariance in the
// Joseph-like form P = (I − G F) P_f (I − G F)ᵀ + G (Q + P_s) Gᵀ, equal to the textbook
// P_f + G (P_s − P_p) Gᵀ but a sum of positive semi-definite terms: the textbook difference of
// two large matrices loses positive definiteness in long dives (the 1433 s dive).
void smooth(FilterPass& pass, const std::vector<Epoch>& epochs, const Model& model,
            const std::vector<double>& noise_scale, Guard& guard) {
  for (std::size_t k = pass.filtered.size() - 1; k-- > 0;) {
    const Covariance noise = noise_scale[k + 1] * model.noise(epochs[k + 1]);
    const Covariance& pp = pass.predicted_cov[k + 1];
    const Covariance& f = pass.transition[k + 1];
    const Covariance gain = pp.ldlt().solve(f * pass.filtered_cov[k]).transpose();
    pass.filtered[k] += gain * (pass.filtered[k + 1] - pass.predicted[k + 1]);
    const Covariance reduce = Covariance::Identity() - gain * f;
    pass.filtered_cov[k] = reduce * pass.filtered_cov[k] * reduce.transpose() +
                           gain * (noise + pass.filtered_cov[k + 1]) * gain.transpose();
    guard.keep(pass.filtered[k], pass.filtered_cov[k], epochs[k].t_s, "smoother");
  }
}

// The epoch by which half of the dive's kicking distance (per unit stride) is swum: where the
// summary reads "the" stride of a dive along which it may change.
std::size_t middle_of_kicking(const std::vector<Epoch>& epochs) {
  double total = 0.0;
  for (const Epoch& e : epochs) total += e.direction_integral.norm();
  double so_far = 0.0;
  for (std::size_t k = 0; k < epochs.size(); ++k) {
    so_far += epochs[k].direction_integral.norm();
    if (so_far >= 0.5 * total) return k;
  }
  return epochs.size() / 2;
}

// The innovation check (issue 15: "an innovation check at each fix that widens the uncertainty
// when the model was wrong instead of snapping to the fix"). A fix beyond the χ²(2) 99 % point
// says the model went wrong since the fix before by more than its covariance allowed. The
// process noise of that span is scaled up until the fix is a typical one (χ² ≈ 2) and the
// filter rerun, so that the smoother spreads the correction along the span and widens its
// ellipses, rather than bending the track onto the fix at the last moment or dropping the fix.
FilterPass filter_with_innovation_check(const std::vector<Epoch>& epochs,
                                        const std::vector<LocalFix>& fixes, const Model& model,
                                        const State& x, const Covariance& p, Guard& guard,
                                        std::vector<double>& noise_scale,
                                        std::vector<InconsistentFix>& inconsistent) {
  constexpr int kPasses = 6;
  noise_scale.assign(epochs.size(), 1.0);
  FilterPass pass = run_filter(epochs, fixes, model, noise_scale, x, p, guard);
  for (std::size_t j = 0; j < pass.fix_chi_square.size(); ++j) {
    if (pass.fix_chi_square[j] > kFixChiSquare99)
      inconsistent.push_back({j, fixes[j].t_s, pass.fix_chi_square[j], 1.0});
  }
  for (int round = 0; round < kPasses && !inconsistent.empty(); ++round) {
    bool changed = false;
    for (InconsistentFix& bad : inconsistent) {
      const double chi_square = pass.fix_chi_square[bad.fix];
      if (chi_square < 2.5) continue;
      const std::size_t to = pass.fix_epoch[bad.fix];
      const std::size_t from = bad.fix > 0 ? pass.fix_epoch[bad.fix - 1] + 1 : 1;
      const double factor = std::min(chi_square / 2.0, 1e4);
      for (std::size_t k = from; k <= to; ++k) noise_scale[k] *= factor;
      bad.inflation *= factor;
      changed = true;
    }
    if (!changed) break;
    pass = run_filter(epochs, fixes, model, noise_scale, x, p, guard);
  }
  return pass;
}

// Without a compass the track's orientation is unknown; two fixes fix it: rotate the dead
// reckoned displacement between them onto the measured one.
double heading_offset_from_fixes(const DeadReckoningInput& input, const std::vector<Epoch>& epochs,
                                 double stride_m) {
  const LocalFix& first = input.fixes.front();
  const LocalFix& last = input.fixes.back();
  Eigen::Vector2d reckoned = Eigen::Vector2d::Zero();
  for (const Epoch& e : epochs) {
    if (e.t_s > first.t_s && e.t_s <= last.t_s) reckoned += stride_m * e.direction_integral;
  }
  const Eigen::Vector2d measured = last.position_en_m - first.position_en_m;
  if (reckoned.norm() < 1.0 || measured.norm() < 1.0) return 0.0;
  // Heading is clockwise from north: atan2(east, north).
  return std::atan2(measured.x(), measured.y()) - std::atan2(reckoned.x(), reckoned.y());
}

void report(const InputAudit& audit, const Guard& guard, std::vector<std::string>& warnings) {
  const auto counted = [&warnings](std::size_t count, const std::string& what) {
    if (count > 0) warnings.push_back("dead reckoning: " + std::to_string(count) + " " + what);
  };
  counted(audit.bad_speed_rows, "rows with a non-finite or negative speed were taken as no motion");
  counted(audit.undirected_rows,
          "moving rows without a heading: their distance widens the ellipses in every direction");
  counted(audit.backward_steps, "steps where time goes backwards (taken as no time)");
  if (audit.gaps > 0) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "%zu gaps in the samples (first at t = %.2f s, longest %.2f s): integrated "
                  "across with widened uncertainty",
                  audit.gaps, audit.first_gap_t_s, audit.longest_gap_s);
    warnings.emplace_back(text);
  }
  if (const std::string repaired = guard.health.warning("dead reckoning"); !repaired.empty()) {
    warnings.push_back(repaired);
  }
}

// A fix more than a second outside the log is used at its nearest end (fix_at_epoch): say so.
void warn_fixes_outside(const DeadReckoningInput& input, std::vector<std::string>& warnings) {
  for (const LocalFix& fix : input.fixes) {
    const double outside_s = std::max(input.t_s.front() - fix.t_s, fix.t_s - input.t_s.back());
    if (outside_s <= 1.0) continue;
    char text[200];
    std::snprintf(text, sizeof text,
                  "dead reckoning: the fix at t = %.1f s lies %.1f s outside the log; it is used "
                  "at the log's nearest end with its σ widened for the motion in between",
                  fix.t_s, outside_s);
    warnings.emplace_back(text);
  }
}

}  // namespace

double heading_bias_prior_deg(const DeadReckoningInput& input) {
  std::vector<double> sigmas;
  sigmas.reserve(input.heading_sigma_deg.size());
  for (const double s : input.heading_sigma_deg) {
    if (!std::isnan(s)) sigmas.push_back(s);
  }
  double prior_deg = 0.0;
  if (!sigmas.empty()) {
    const auto middle = sigmas.begin() + static_cast<std::ptrdiff_t>(sigmas.size() / 2);
    std::nth_element(sigmas.begin(), middle, sigmas.end());
    prior_deg = *middle;
  }
  // The attitude filter's σ knows its noise, not an uncalibrated compass's hard iron: a few
  // tens of µT against a ~20 µT horizontal field bends headings by up to ~45°.
  if (input.compass_uncalibrated) prior_deg = std::max(prior_deg, kUncalibratedCompassSigma_deg);
  // Nor does it know how well the compass was calibrated: the fit's standard errors do.
  if (input.heading_absolute) prior_deg = std::hypot(prior_deg, input.compass_sigma_deg);
  return prior_deg;
}

DeadReckoningResult reconstruct_dive(const DeadReckoningInput& input,
                                     const DeadReckoningSettings& settings) {
  DeadReckoningResult result;
  InputAudit audit;
  const RowMotion motion = row_motion(input, audit);
  const std::vector<Eigen::Vector2d>& displacements = motion.displacement;
  std::vector<Epoch> epochs = make_epochs(input, motion, settings, audit);
  State x = State::Zero();
  Covariance p = Covariance::Zero();
  x.segment<2>(kCurrentEast) = settings.current_en_mps;
  x[kStride] = settings.stride_m;
  p.block<2, 2>(kCurrentEast, kCurrentEast) =
      std::pow(settings.current_sigma_mps, 2) * Eigen::Matrix2d::Identity();
  p(kStride, kStride) = settings.stride_sigma_m * settings.stride_sigma_m;
  result.heading_bias_prior_sigma_deg = heading_bias_prior_deg(input);
  double bias_sigma_rad = deg_to_rad(result.heading_bias_prior_sigma_deg);
  if (!input.fixes.empty()) {
    // The frame's origin is the first fix; the start is wherever the fixes say.
    p.block<2, 2>(kEast, kEast) =
        std::pow(kUnknownPositionSigma_m, 2) * Eigen::Matrix2d::Identity();
  }
  if (!input.heading_absolute) {
    if (input.fixes.size() >= 2) {
      // The fixes give the whole turn of the track; the mounting's prior takes its share.
      x[kBias] = heading_offset_from_fixes(input, epochs, settings.stride_m) -
                 deg_to_rad(input.mount_yaw_deg);
      bias_sigma_rad = deg_to_rad(20.0);
    } else {
      result.warnings.push_back(
          "no magnetometer and fewer than two fixes: the track's orientation is unknown; it is "
          "drawn with the starting direction as the device's initial heading");
      bias_sigma_rad = 0.0;
    }
  }
  p(kBias, kBias) = bias_sigma_rad * bias_sigma_rad;
  x[kMount] = deg_to_rad(input.mount_yaw_deg);
  p(kMount, kMount) = std::pow(deg_to_rad(input.mount_yaw_sigma_deg), 2);
  if (input.heading_absolute) added_heading_variance(epochs, bias_sigma_rad);
  const Model model{settings, bias_sigma_rad, settings.stride_m};
  warn_fixes_outside(input, result.warnings);
  Guard guard;
  std::vector<double> noise_scale;
  std::vector<InconsistentFix> inconsistent;
  FilterPass pass = filter_with_innovation_check(epochs, input.fixes, model, x, p, guard,
                                                 noise_scale, inconsistent);
  if (settings.smooth) smooth(pass, epochs, model, noise_scale, guard);
  report(audit, guard, result.warnings);
  for (const InconsistentFix& fix : inconsistent) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "dead reckoning: the fix at t = %.1f s disagrees with the dead reckoning "
                  "(chi-square %.1f, 99 %% point 9.2): the model's noise since the fix before "
                  "was inflated %.1f-fold rather than the fix trusted or dropped",
                  fix.t_s, fix.chi_square, fix.inflation);
    result.warnings.emplace_back(text);
  }
  result.inconsistent_fixes = inconsistent.size();

  // Rows between epochs: the epoch's own motion model carried forward with its estimates.
  const std::size_t rows = input.t_s.size();
  result.position_en_m.resize(rows);
  result.cov_en_m2.resize(rows);
  result.speed_mps.resize(rows);
  std::size_t k = 0;
  Eigen::Vector2d partial = Eigen::Vector2d::Zero();
  const auto track_rotation = [](const State& xs) -> Eigen::Matrix2d {
    return xs[kStride] * bias_rotation(xs[kBias] + xs[kMount]);
  };
  Eigen::Matrix2d scaled_rotation = track_rotation(pass.filtered[0]);
  for (std::size_t i = 0; i < rows; ++i) {
    while (k + 1 < epochs.size() && i >= epochs[k + 1].row) {
      ++k;
      partial.setZero();
      scaled_rotation = track_rotation(pass.filtered[k]);
    }
    const State& xs = pass.filtered[k];
    if (i > epochs[k].row) partial += displacements[i];
    const double since_s = input.t_s[i] - epochs[k].t_s;
    result.position_en_m[i] =
        xs.segment<2>(kEast) + scaled_rotation * partial + since_s * xs.segment<2>(kCurrentEast);
    const std::size_t k_next = std::min(k + 1, epochs.size() - 1);
    const double span = epochs[k_next].t_s - epochs[k].t_s;
    const double w = span > 0.0 ? std::clamp(since_s / span, 0.0, 1.0) : 0.0;
    result.cov_en_m2[i] = (1 - w) * pass.filtered_cov[k].block<2, 2>(0, 0) +
                          w * pass.filtered_cov[k_next].block<2, 2>(0, 0);
    result.speed_mps[i] = xs[kStride] * input.speed_per_stride[i];
  }
  const State& final_state = pass.filtered.back();
  const Covariance& final_cov = pass.filtered_cov.back();
  const auto stride_at = [&pass](std::size_t k) {
    return StrideEstimate{pass.filtered[k][kStride],
                          std::sqrt(pass.filtered_cov[k](kStride, kStride))};
  };
  result.stride_prior = {settings.stride_m, settings.stride_sigma_m};
  result.stride_start = stride_at(0);
  result.stride_end = stride_at(epochs.size() - 1);
  const StrideEstimate middle = stride_at(middle_of_kicking(epochs));
  result.stride_m = middle.value_m;
  result.stride_sigma_m = middle.sigma_m;
  result.current_en_mps = final_state.segment<2>(kCurrentEast);
  result.current_cov = final_cov.block<2, 2>(kCurrentEast, kCurrentEast);
  result.heading_bias_deg = rad_to_deg(pass.filtered.front()[kBias]);
  result.heading_bias_sigma_deg = rad_to_deg(std::sqrt(pass.filtered_cov.front()(kBias, kBias)));
  result.mount_yaw_prior_deg = input.mount_yaw_deg;
  result.mount_yaw_prior_sigma_deg = input.mount_yaw_sigma_deg;
  result.mount_yaw_deg = rad_to_deg(pass.filtered.front()[kMount]);
  result.mount_yaw_sigma_deg = rad_to_deg(std::sqrt(pass.filtered_cov.front()(kMount, kMount)));
  return result;
}

}  // namespace divenav
