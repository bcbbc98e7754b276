#include "modes/mode_features.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "math/rotation.hpp"
#include "signal/fir_design.hpp"
#include "signal/fir_filter.hpp"
#include "signal/moving_window.hpp"

namespace divenav {
namespace {

// The IMU samples grouped into frames of `block` consecutive samples (the last may be shorter).
void block_means(const SensorLog& log, std::size_t block, ModeFeatures& f,
                 std::vector<Eigen::Vector3d>& gyro) {
  const std::size_t n = f.imu.size();
  for (std::size_t first = 0; first < n; first += block) {
    const std::size_t end = std::min(n, first + block);
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    double t = 0.0;
    for (std::size_t i = first; i < end; ++i) {
      a += log.accel_mps2[f.imu.rows[i]];
      w += log.gyro_radps[f.imu.rows[i]];
      t += f.imu.t_s[i];
    }
    const auto count = static_cast<double>(end - first);
    f.first_imu.push_back(first);
    f.t_s.push_back(t / count);
    f.accel_mps2.push_back(a / count);
    gyro.push_back(w / count);
  }
}

int even_order(double span_s, double rate_hz) {
  const int order = static_cast<int>(std::lround(span_s * rate_hz));
  return std::max(2, order + order % 2);
}

FilteredSignal apply(const FirDesign& design, const std::vector<double>& x, bool causal) {
  return causal ? filter_causal(design, x) : filter_zero_phase(design, x);
}

std::vector<Eigen::Vector3d> filter_axes(const FirDesign& design,
                                         const std::vector<Eigen::Vector3d>& values, bool causal,
                                         FilteredSignal* last = nullptr) {
  std::vector<Eigen::Vector3d> out(values.size());
  for (int axis = 0; axis < 3; ++axis) {
    const FilteredSignal filtered = apply(design, axis_of(values, axis), causal);
    for (std::size_t i = 0; i < values.size(); ++i) out[i][axis] = filtered.values[i];
    if (last) *last = filtered;
  }
  return out;
}

// Angular spread of unit vectors in a centred window: acos of the mean resultant length, which
// for small spreads is the RMS angle from the mean direction.
std::vector<double> direction_spread_deg(const std::vector<Eigen::Vector3d>& directions,
                                         std::size_t half) {
  std::vector<Eigen::Vector3d> prefix(directions.size() + 1, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < directions.size(); ++i) prefix[i + 1] = prefix[i] + directions[i];
  std::vector<double> out(directions.size());
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const std::size_t lo = i >= half ? i - half : 0;
    const std::size_t hi = std::min(directions.size(), i + half + 1);
    const double resultant = ((prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo)).norm();
    out[i] = rad_to_deg(std::acos(std::clamp(resultant, -1.0, 1.0)));
  }
  return out;
}

// Gravity in the device frame, propagated by the gyroscope (a world-fixed vector turns as
// dg/dt = -w x g in the body) and pulled toward the specific force with time constant tau.
std::vector<Eigen::Vector3d> gravity_pass(const std::vector<Eigen::Vector3d>& accel,
                                          const std::vector<Eigen::Vector3d>& gyro, double dt,
                                          double tau_s, bool backward) {
  const std::size_t n = accel.size();
  std::vector<Eigen::Vector3d> out(n);
  const double gain = std::min(1.0, dt / tau_s);
  Eigen::Vector3d g = backward ? accel.back() : accel.front();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = backward ? n - 1 - k : k;
    const Eigen::Vector3d turn = (backward ? dt : -dt) * gyro[i];
    g = exp_rotation(turn) * g;
    g += gain * (accel[i] - g);
    out[i] = g;
  }
  return out;
}

std::vector<double> forward_acceleration(const std::vector<Eigen::Vector3d>& accel,
                                         const std::vector<Eigen::Vector3d>& gyro, double rate_hz,
                                         double tau_s) {
  const double dt = 1.0 / rate_hz;
  const auto ahead = gravity_pass(accel, gyro, dt, tau_s, false);
  const auto behind = gravity_pass(accel, gyro, dt, tau_s, true);
  std::vector<double> out(accel.size());
  for (std::size_t i = 0; i < accel.size(); ++i) {
    out[i] = accel[i].x() - 0.5 * (ahead[i].x() + behind[i].x());
  }
  return out;
}

// Says what a too slow log allows, in the user's terms (the issue-14 finding: a 1 Hz log).
std::string too_slow_message(double rate_hz, const ModeFeatureSettings& settings) {
  char text[400];
  std::snprintf(text, sizeof text,
                "the IMU samples at %.3g Hz, too slowly for motion modes and fin kicks: the "
                "%.3g-%.3g Hz kick band must reach at least %.3g Hz, which needs a rate above "
                "%.3g Hz. Modes are 'unknown' and no distance comes from kicks; depth, attitude "
                "and GPS fixes are still used",
                rate_hz, settings.band_low_hz, settings.band_high_hz, settings.band_top_at_least_hz,
                slowest_feature_rate_hz(settings));
  return text;
}

// Causal: the first `order` frames depend on the held start. Zero phase: the padding reaches a
// frame only through the kernel's far taps, so only the frames within its support (all but
// `transient_energy` of its energy) of either end are marked; the 20 s filter would mark 20 s.
void mark_transients(const FirDesign& band, FilteredSignal& edges,
                     const ModeFeatureSettings& settings, ModeFeatures& f) {
  if (!settings.causal) {
    const std::size_t settle =
        std::min(f.size() / 2, zero_phase_support(band, 1.0 - settings.transient_energy));
    edges.transient_start = edges.transient_end = settle;
  }
  f.transient.resize(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) f.transient[i] = edges.is_transient(i) ? 1 : 0;
}

}  // namespace

double slowest_feature_rate_hz(const ModeFeatureSettings& settings) {
  const double top_hz = std::max(settings.band_top_at_least_hz, settings.band_low_hz);
  return std::max(top_hz / (0.9 * 0.5), 2.0 * settings.smooth_hz);
}

ModeFeatures compute_mode_features(const SensorLog& log, const ModeFeatureSettings& settings) {
  ModeFeatures f;
  f.imu = sample_index(log, SampledSensor::imu);
  if (f.imu.size() < 8 || f.imu.rate_hz <= 0.0) return f;
  const auto block =
      static_cast<std::size_t>(std::max(1.0, std::floor(f.imu.rate_hz / settings.feature_rate_hz)));
  f.rate_hz = f.imu.rate_hz / static_cast<double>(block);
  if (f.rate_hz <= slowest_feature_rate_hz(settings)) {
    f.unavailable = too_slow_message(f.rate_hz, settings);
    f.rate_hz = 0.0;
    return f;
  }
  std::vector<Eigen::Vector3d> gyro;
  block_means(log, block, f, gyro);
  const double nyquist_hz = 0.5 * f.rate_hz;
  const bool causal = settings.causal;
  const int order = even_order(settings.filter_span_s, f.rate_hz);
  const FirDesign band =
      design_fir1({FirBand::bandpass, order, settings.band_low_hz,
                   std::min(settings.band_high_hz, 0.9 * nyquist_hz), f.rate_hz});
  const FirDesign smooth =
      design_fir1({FirBand::lowpass, even_order(settings.smooth_span_s, f.rate_hz),
                   settings.smooth_hz, 0.0, f.rate_hz});
  FilteredSignal edges;
  f.band_accel_mps2 = filter_axes(band, f.accel_mps2, causal, &edges);
  f.band_gyro_radps = filter_axes(band, gyro, causal);
  f.magnitude_mps2 = norms_of(f.accel_mps2);
  f.band_magnitude_mps2 = apply(band, f.magnitude_mps2, causal).values;
  f.smooth_magnitude_mps2 = apply(smooth, f.magnitude_mps2, causal).values;
  for (const Eigen::Vector3d& g : filter_axes(smooth, f.accel_mps2, causal)) {
    f.gravity_dir.push_back(g.normalized());
  }
  const auto half = static_cast<std::size_t>(0.5 * settings.window_s * f.rate_hz);
  f.accel_activity_mps2 = moving_rms(norms_of(f.band_accel_mps2), half);
  f.gyro_activity_radps = moving_rms(norms_of(f.band_gyro_radps), half);
  if (settings.vibration_hz < 0.9 * nyquist_hz) {
    const FirDesign high = design_fir1(
        {FirBand::highpass, even_order(2.0, f.rate_hz), settings.vibration_hz, 0.0, f.rate_hz});
    f.vibration_mps2 = moving_rms(norms_of(filter_axes(high, f.accel_mps2, causal)), half);
  } else {
    f.vibration_mps2.assign(f.size(), 0.0);  // the log is too slow to see vibration
  }
  f.tilt_spread_deg = direction_spread_deg(
      f.gravity_dir, static_cast<std::size_t>(0.5 * settings.tilt_window_s * f.rate_hz));
  f.forward_accel_mps2 =
      forward_acceleration(f.accel_mps2, gyro, f.rate_hz, settings.gravity_time_constant_s);
  std::vector<double> rate(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) rate[i] = gyro[i].norm();
  f.turn_rate_radps = moving_mean(rate, static_cast<std::size_t>(0.5 * f.rate_hz));
  mark_transients(band, edges, settings, f);
  f.band_spec = band.spec;
  f.smooth_spec = smooth.spec;
  f.causal = causal;
  f.band_settle_s = static_cast<double>(edges.transient_start) / f.rate_hz;
  f.band_delay_s = causal ? band.group_delay_s() : 0.0;
  return f;
}

}  // namespace divenav
