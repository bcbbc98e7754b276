#pragma once
// The diver's horizontal dead reckoning (docs/position.md): an extended Kalman filter with a
// Rauch–Tung–Striebel smoother over the state [east, north, current east, current north, stride,
// heading bias, mounting yaw]. Motion: displacement = stride · R(heading bias + mounting) ·
// ∫ speed-per-stride · (sin ψ, cos ψ) dt + current · dt. Surface GPS fixes are position
// measurements; with entry and exit fixes the smoother estimates current and stride and spreads the
// closing error the way the covariance says. Rests need no special update: no kicks means no speed
// through the water.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace divenav {

struct LocalFix {
  double t_s = 0.0;
  Eigen::Vector2d position_en_m = Eigen::Vector2d::Zero();
  double sigma_m = 5.0;
};

struct DeadReckoningInput {
  std::vector<double> t_s;
  std::vector<double> heading_deg;       // of the device's +x (travel: + mount_yaw_deg)
  std::vector<double> speed_per_stride;  // s⁻¹, from the kick speed model
  std::vector<LocalFix> fixes;           // in the local ENU frame
  bool heading_absolute = true;          // false without a magnetometer
  // Per row: the attitude method's 1σ heading error. The filter's heading-bias state is one
  // slowly varying error for the whole dive; its prior σ is the median of these (a typical
  // row's), combined with the compass calibration's σ below (see heading_bias_prior_deg).
  std::vector<double> heading_sigma_deg;
  double compass_sigma_deg = 0.0;     // what the magnetometer correction may leave, 1σ
  bool compass_uncalibrated = false;  // hard iron unknown: the compass may be off by tens of °
  // The device's yaw in its housing: travel heading = heading_deg + mount_yaw_deg
  // (position/mounting_estimate.hpp), with its 1σ; a constant state of the filter.
  double mount_yaw_deg = 0.0;
  double mount_yaw_sigma_deg = 0.0;
};

// The heading-bias prior (1σ, degrees) the filter starts from, from the input's σ: the median
// per-row σ (at least kUncalibratedCompassSigma_deg when the compass kept its hard iron), then
// combined with the compass calibration's σ when headings are absolute.
inline constexpr double kUncalibratedCompassSigma_deg = 25.0;
[[nodiscard]] double heading_bias_prior_deg(const DeadReckoningInput& input);

struct DeadReckoningSettings {
  double stride_m = 0.85;  // prior distance per kick cycle
  // Prior 1σ, 14 % of the prior stride. Development fit (session 5, scripts/ellipse_fit.sh and
  // docs/position.md, "Calibration of the ellipses"):
  // on dives whose current changes (families varying and field, seeds 1–16, entry + exit fixes)
  // the 95 % ellipses held 0.983 / 0.945 of rows with 0.17 (20 %) and 0.955 / 0.939 with 0.12;
  // 0.12 also spans the strides seen (simulator 0.7–1.0 m, the independent evaluation's
  // 0.76–0.97 m) within 1.3σ of 0.85 m.
  double stride_sigma_m = 0.12;
  // Stride drift over the dive, m/√s: divers' kick length changes with fatigue and trim by
  // 6–15 % over a dive (issue 15's field conditions); a walk whose 1σ over a 40-minute dive is
  // 10 % of the prior stride: 0.085 m / √2400 s.
  double stride_walk_m_per_rts = 1.7e-3;
  Eigen::Vector2d current_en_mps = Eigen::Vector2d::Zero();  // prior mean
  // Prior 1σ per axis: tidal streams at dive sites run to 0.5 m/s and more (divers plan around
  // slack water); 0.2 m/s. With 0.1 m/s (before issue 15) a current of 0.15 m/s was a 1.5σ
  // surprise, and beside the current's walk the smoother then gave a constant current's drift
  // to the walk (RMS 1.22 % against 0.94 % on development seeds 1–4 with 0.15 m/s).
  double current_sigma_mps = 0.2;
  // Current drift, m/s/√s: a semi-diurnal tidal stream of amplitude 0.5 m/s changes by up to
  // 2π·0.5/44700 s ≈ 7·10⁻⁵ m/s² (0.17 m/s in 40 minutes at mid-tide), and a diver crossing a
  // reef or a wreck's lee meets eddies of the same order: a walk whose 1σ over a 40-minute dive
  // is 0.1 m/s per axis, 0.1 / √2400 s. The development fit agrees where the current changes
  // (error/σ 0.97–1.22 on the varying and field dives); where it is steady, two fixes cannot
  // tell, and the ellipses are about 2.2 times too wide (docs/position.md).
  double current_walk_mps_per_rts = 2e-3;
  double heading_bias_time_constant_s = 900.0;
  double speed_noise_mps_per_rthz = 0.02;  // white error of the speed model
  double epoch_rate_hz = 10.0;             // filter rate (the IMU grid is summed into epochs)
  double gap_intervals = 3.0;              // a step this many median steps long is a gap
  double gap_speed_sigma_mps = 0.3;        // 1σ of the unseen motion per axis across a gap
  bool smooth = true;                      // false: forward filter only (real-time view)
};

struct StrideEstimate {
  double value_m = 0.0;
  double sigma_m = 0.0;
};

struct DeadReckoningResult {
  std::vector<Eigen::Vector2d> position_en_m;  // one per input row
  std::vector<Eigen::Matrix2d> cov_en_m2;
  std::vector<double> speed_mps;  // horizontal speed through the water
  // The stride is a random walk: smoothed where half the dive's kicking is done (stride_m), at
  // the start and at the end; the prior beside them shows what the fixes could tell.
  double stride_m = 0.0;
  double stride_sigma_m = 0.0;
  StrideEstimate stride_start;
  StrideEstimate stride_end;
  StrideEstimate stride_prior;
  Eigen::Vector2d current_en_mps = Eigen::Vector2d::Zero();
  Eigen::Matrix2d current_cov = Eigen::Matrix2d::Zero();
  double heading_bias_prior_sigma_deg = 0.0;  // heading_bias_prior_deg of the input
  double heading_bias_deg = 0.0;              // smoothed, at the start of the dive
  double heading_bias_sigma_deg = 0.0;
  double mount_yaw_deg = 0.0;  // smoothed
  double mount_yaw_sigma_deg = 0.0;
  std::size_t inconsistent_fixes = 0;  // beyond the χ²(2) 99 % point: covariance inflated
  double mount_yaw_prior_deg = 0.0;    // the input's
  double mount_yaw_prior_sigma_deg = 0.0;
  std::vector<std::string> warnings;
};

[[nodiscard]] DeadReckoningResult reconstruct_dive(const DeadReckoningInput& input,
                                                   const DeadReckoningSettings& settings);

}  // namespace divenav
