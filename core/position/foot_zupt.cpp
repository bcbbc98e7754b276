#include "position/foot_zupt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "geo/earth_model.hpp"
#include "io/input_error.hpp"
#include "math/rotation.hpp"

namespace divenav {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

void check_log(const SensorLog& log) {
  if (log.size() < 2) throw InputError(log.source, 0, 0, "foot track needs at least two rows");
  if (log.accel_mps2.size() != log.size() || log.gyro_radps.size() != log.size()) {
    throw InputError(log.source, 0, 0, "foot track needs accelerometer and gyroscope columns");
  }
  for (std::size_t i = 1; i < log.size(); ++i) {
    if (log.t_s[i] < log.t_s[i - 1]) {
      throw InputError(log.source, 0, 0,
                       "time goes backwards at data row " + std::to_string(i + 1));
    }
  }
}

// [begin, end) of the first run of `flag` at or after row `from`; begin == size() when none.
std::pair<std::size_t, std::size_t> first_run(const std::vector<bool>& flag, std::size_t from) {
  const auto begin = std::find(flag.begin() + static_cast<long>(from), flag.end(), true);
  const auto end = std::find(begin, flag.end(), false);
  return {static_cast<std::size_t>(begin - flag.begin()),
          static_cast<std::size_t>(end - flag.begin())};
}

// Mean and per-axis standard deviation of the valid samples of rows [first, end).
struct SampleStats {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();
  std::size_t count = 0;
};

SampleStats stats(const std::vector<Eigen::Vector3d>& x, std::size_t first, std::size_t end) {
  SampleStats s;
  Eigen::Vector3d sum_squares = Eigen::Vector3d::Zero();
  for (std::size_t i = first; i < end; ++i) {
    if (is_missing(x[i])) continue;
    s.mean += x[i];
    sum_squares += x[i].cwiseAbs2();
    ++s.count;
  }
  if (s.count == 0) return s;
  s.mean /= static_cast<double>(s.count);
  s.sigma =
      (sum_squares / static_cast<double>(s.count) - s.mean.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  return s;
}

// Levelling from the mean specific force at rest (f = g (sin p, cos p sin r, cos p cos r) in our
// convention) with the given heading.
Eigen::Quaterniond level_attitude(const Eigen::Vector3d& mean_force, double heading_deg) {
  const double pitch = std::atan2(mean_force.x(), std::hypot(mean_force.y(), mean_force.z()));
  const double roll = std::atan2(mean_force.y(), mean_force.z());
  return attitude_from_heading_pitch_roll(heading_deg, rad_to_deg(pitch), rad_to_deg(roll));
}

double rms(const Eigen::Vector3d& v) {
  return std::sqrt(v.squaredNorm() / 3.0);
}

// What the first rest gives: levelling, gyro bias, white noise.
struct Alignment {
  std::size_t first_row = 0;
  ZuptFilterInitial initial;
  ZuptFilterNoise noise;
  FootNoiseMeasurement measurement;
  double zero_rate_sigma_radps = 0.0;  // per-sample gyro σ for zero-rate updates
};

Alignment align(const SensorLog& log, const StanceDetection& stance, const FootSettings& settings) {
  const auto [first, stance_end] = first_run(stance.stance, 0);
  if (first == log.size()) {
    throw InputError(log.source, 0, 0,
                     "no stance phase found (foot never still with |accel| ≈ g): not a "
                     "foot-mounted recording?");
  }
  // Levelling, gyro bias and noise come from the first rest (stance with the foot truly still)
  // inside the first stance, or from the whole first stance when it never rests.
  auto [rest_begin, rest_end] = first_run(stance.rest, first);
  if (rest_begin >= stance_end) std::tie(rest_begin, rest_end) = std::pair{first, stance_end};
  const SampleStats force = stats(log.accel_mps2, rest_begin, rest_end);
  const SampleStats rate = stats(log.gyro_radps, rest_begin, rest_end);
  const double rest_s = log.t_s[rest_end - 1] - log.t_s[rest_begin];
  const double dt_s = log.median_interval_s();
  const bool long_rest =
      rest_s >= settings.min_rest_for_measurement_s && rate.count > 1 && dt_s > 0.0;
  Alignment a;
  a.first_row = first;
  a.noise = settings.noise;
  if (settings.measure_noise && long_rest) {
    // White noise of density N sampled every dt has per-sample σ = N / √dt.
    a.noise.accel_noise_density_mps2_per_sqrt_hz = rms(force.sigma) * std::sqrt(dt_s);
    a.noise.gyro_noise_density_radps_per_sqrt_hz = rms(rate.sigma) * std::sqrt(dt_s);
    a.measurement.measured = true;
  }
  a.measurement.rest_s = rest_s;
  a.measurement.accel_noise_density_mps2_per_sqrt_hz = a.noise.accel_noise_density_mps2_per_sqrt_hz;
  a.measurement.gyro_noise_density_radps_per_sqrt_hz = a.noise.gyro_noise_density_radps_per_sqrt_hz;
  a.zero_rate_sigma_radps = std::max(
      a.noise.gyro_noise_density_radps_per_sqrt_hz / std::sqrt(std::max(dt_s, 1e-6)), 1e-4);

  a.initial.device_to_enu = level_attitude(force.mean, settings.initial_heading_deg);
  a.initial.heading_sigma_rad = deg_to_rad(settings.initial_heading_sigma_deg);
  a.initial.gyro_bias_radps = rate.mean;
  // A long rest pins the bias to its standard error (plus a small floor for turn-on drift).
  a.initial.gyro_bias_sigma_radps =
      long_rest ? std::hypot(rms(rate.sigma) / std::sqrt(static_cast<double>(rate.count)), 5e-5)
                : settings.initial_gyro_bias_sigma_radps;
  a.initial.accel_bias_sigma_mps2 = settings.initial_accel_bias_sigma_mps2;
  return a;
}

// The ZUPT residuals r at stance entry after swings of duration T: a random walk of density
// q leaves E r² = q² T per axis, so r/√T samples q (horizontal pooled over east and north).
struct SwingStatistics {
  Eigen::Vector2d sum_squares = Eigen::Vector2d::Zero();  // (horizontal, vertical) Σ r²/T
  std::size_t swings = 0;
  void add(const Eigen::Vector3d& residual_mps, double duration_s) {
    sum_squares += Eigen::Vector2d(residual_mps.head<2>().squaredNorm() / 2.0,
                                   residual_mps.z() * residual_mps.z()) /
                   duration_s;
    ++swings;
  }
  [[nodiscard]] Eigen::Vector3d density_mps2_per_sqrt_hz() const {
    const Eigen::Vector2d rms = (sum_squares / static_cast<double>(swings)).cwiseSqrt();
    return {rms.x(), rms.x(), rms.y()};
  }
};

// The level-floor model (FootSettings::level_floor): at the middle of each stance (the foot flat
// on the floor) the height is held to the floor's, unless it changed like a stair's rise.
class FloorModel {
 public:
  explicit FloorModel(const FootSettings& settings) : settings_(settings) {}

  void at_mid_stance(ZuptKalmanFilter& filter) {
    const double height_m = filter.position_m().z();
    if (std::isnan(floor_height_m_)) {
      floor_height_m_ = height_m;  // the first stance defines the floor
    } else if (std::abs(height_m - floor_height_m_) < settings_.stair_rise_threshold_m) {
      // Each stance on the floor's own height, its unevenness independent from one stance to
      // the next (not a walk that would let the height drift a centimetre a step again).
      filter.update_height(floor_height_m_, settings_.floor_step_sigma_m);
      ++updates_;
    } else {
      floor_height_m_ = height_m;  // stairs or a kerb: a new level from here
      ++levels_;
    }
  }
  [[nodiscard]] std::size_t updates() const { return updates_; }
  [[nodiscard]] std::size_t levels() const { return levels_; }

 private:
  const FootSettings& settings_;
  double floor_height_m_ = std::numeric_limits<double>::quiet_NaN();
  std::size_t updates_ = 0;
  std::size_t levels_ = 1;
};

// The middle row of the stance that starts at `row`.
std::size_t mid_stance_row(const StanceDetection& stance, std::size_t row) {
  std::size_t end = row;
  while (end < stance.stance.size() && stance.stance[end]) ++end;
  return row + (end - row) / 2;
}

// One forward pass of the filter over the log; fills `track` when given.
SwingStatistics run_pass(const SensorLog& log, const StanceDetection& stance, const Alignment& a,
                         const FootSettings& settings, double gravity,
                         const Eigen::Vector3d& swing_noise, FootTrack* track) {
  ZuptKalmanFilter filter(a.initial, a.noise, gravity, settings.timing);
  SwingStatistics swings;
  Eigen::Vector3d f = log.accel_mps2[a.first_row], w = log.gyro_radps[a.first_row];
  double toe_off_s = log.t_s[a.first_row];
  bool was_stance = true;
  FloorModel floor(settings);
  std::size_t floor_row = mid_stance_row(stance, a.first_row);
  for (std::size_t i = a.first_row; i < log.size(); ++i) {
    const double dt = i > a.first_row ? log.t_s[i] - log.t_s[i - 1] : 0.0;
    if (!is_missing(log.accel_mps2[i])) f = log.accel_mps2[i];
    if (!is_missing(log.gyro_radps[i])) w = log.gyro_radps[i];
    // A repeated timestamp carries no time and repeats a sample: no prediction, no update.
    if (i == a.first_row || dt > 0.0) {
      const bool in_stance = stance.stance[i];
      if (was_stance && !in_stance) {
        filter.set_motion_noise(swing_noise);
        toe_off_s = log.t_s[i - 1];
      }
      filter.predict(dt, f, w);
      if (in_stance && !was_stance) {
        swings.add(filter.zero_velocity_residual_mps(), log.t_s[i] - toe_off_s);
      }
      if (in_stance) {
        const double turning = filter.corrected_rate_radps(w).norm();
        filter.update_zero_velocity(
            std::hypot(settings.zupt_sigma_floor_mps, settings.contact_lever_arm_m * turning));
        if (!was_stance) filter.set_motion_noise(Eigen::Vector3d::Zero());  // heel strike
      }
      if (stance.rest[i]) filter.update_zero_rate(w, a.zero_rate_sigma_radps);
      if (in_stance && !was_stance) floor_row = mid_stance_row(stance, i);
      if (settings.level_floor && in_stance && i >= floor_row) {
        floor.at_mid_stance(filter);  // once a stance (>=: the middle row may repeat a time)
        floor_row = stance.stance.size();
      }
      was_stance = in_stance;
    }
    if (!track) continue;
    track->position_m[i] = filter.position_m();
    track->velocity_mps[i] = filter.velocity_mps();
    track->device_to_enu[i] = filter.device_to_enu();
    track->covariance_en_m2[i] = filter.horizontal_covariance_m2();
  }
  if (track) {
    track->floor_updates = floor.updates();
    track->floor_levels = floor.levels();
    track->final_gyro_bias_radps = filter.gyro_bias_radps();
    track->final_accel_bias_mps2 = filter.accel_bias_mps2();
  }
  return swings;
}

FootTrack empty_track(const SensorLog& log, const StanceDetection& stance, const Alignment& a) {
  const std::size_t n = log.size();
  const Eigen::Vector3d nan3(kNan, kNan, kNan);
  FootTrack track;
  track.t_s = log.t_s;
  track.position_m.assign(n, nan3);
  track.velocity_mps.assign(n, nan3);
  track.device_to_enu.assign(n, Eigen::Quaterniond(kNan, kNan, kNan, kNan));
  track.covariance_en_m2.assign(n, Eigen::Matrix2d::Constant(kNan));
  track.stance = stance.stance;
  track.stance_phases = stance.phases;
  track.first_row = a.first_row;
  track.noise = a.measurement;
  return track;
}

}  // namespace

FootTrack reconstruct_foot_track(const SensorLog& log, const FootSettings& settings) {
  check_log(log);
  const double gravity = normal_gravity_mps2(settings.latitude_deg);
  const StanceDetection stance =
      detect_stance(log.t_s, log.accel_mps2, log.gyro_radps, gravity, settings.stance);
  const Alignment alignment = align(log, stance, settings);
  // Pass 1 measures the swing noise from this walk's own ZUPT residuals; pass 2 uses it, so the
  // covariance grows between ZUPTs as this sensor on this foot really drifts.
  Eigen::Vector3d swing_noise =
      Eigen::Vector3d::Constant(settings.swing_noise_density_mps2_per_sqrt_hz);
  const SwingStatistics measured =
      run_pass(log, stance, alignment, settings, gravity, swing_noise, nullptr);
  const bool swing_measured =
      settings.measure_swing_noise && measured.swings >= settings.min_swings_for_measurement;
  if (swing_measured) swing_noise = measured.density_mps2_per_sqrt_hz();
  FootTrack track = empty_track(log, stance, alignment);
  track.swing_noise_density_mps2_per_sqrt_hz = swing_noise;
  track.swings = measured.swings;
  track.swing_noise_measured = swing_measured;
  (void)run_pass(log, stance, alignment, settings, gravity, swing_noise, &track);
  return track;
}

double FootTrack::horizontal_path_length_m() const {
  double length = 0.0;
  for (std::size_t i = first_row + 1; i < position_m.size(); ++i) {
    length += (position_m[i] - position_m[i - 1]).head<2>().norm();
  }
  return length;
}

double FootTrack::final_displacement_m() const {
  return position_m.empty() ? 0.0 : (position_m.back() - position_m[first_row]).norm();
}

double FootTrack::final_horizontal_displacement_m() const {
  return position_m.empty() ? 0.0 : (position_m.back() - position_m[first_row]).head<2>().norm();
}

}  // namespace divenav
