#pragma once
// The features of motion-mode and kick detection, on the IMU samples of a log brought to a
// feature rate of about 20 Hz (block means: the diver's signals lie below 4 Hz):
//  - the seed's signals (§3, FIR filtering): each accelerometer axis band-passed (gravity and
//    high-frequency noise removed), the magnitude of the specific force, and that magnitude
//    low-passed; fir1-equivalent filters applied with zero phase. The seed's band was 0.5–4 Hz
//    with 100 taps at 15 Hz (6.7 s), which passed a 0.44 Hz kick at 0.09 of its amplitude;
//    divers kick at 0.3–1.5 Hz, so the band starts at 0.27 Hz and spans 36 s, which a 0.05 Hz
//    wide edge needs (zero-phase gain 0.88 at 0.3 Hz, 1.00 from 0.35 Hz, 0.025 at 0.25 Hz and
//    none at 0.2 Hz: a swell's rocking, with periods of 5 s and more, stays out). The long
//    filter costs nothing extra: zero-phase filters are applied through the DFT;
//  - the band-passed gyroscope (a fin kick pitches and rolls the body at the cadence);
//  - moving RMS of the band-passed vectors (activity), of the accelerometer above 5 Hz
//    (vibration: a rolling board), the spread of the gravity direction (a calibration
//    figure-eight or any large re-orientation), and the linear acceleration along the device's
//    +x (forward) axis from a gyro-propagated gravity estimate (the deceleration of a glide).
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "io/sensor_log.hpp"
#include "signal/fir_design.hpp"
#include "signal/sensor_samples.hpp"

namespace divenav {

struct ModeFeatureSettings {
  double feature_rate_hz = 20.0;  // block means bring faster logs down to about this rate
  double band_low_hz = 0.27;      // the seed's band-pass was 0.5–4 Hz; see above
  double band_high_hz = 4.0;
  double filter_span_s = 36.0;  // of the band-pass; the seed's 100 taps at 15 Hz were 6.7 s
  // The seed's low-pass of the magnitude and of gravity (its direction): a slow kick's ±4° pitch
  // passes it, which the tilt rule's 15° ignores, and its short kernel keeps the re-orientation
  // edges sharp.
  double smooth_hz = 0.5;
  double smooth_span_s = 100.0 / 15.0;
  // Kicks need the band to reach at least this (most divers kick faster than the seed's 0.5 Hz
  // band edge): it sets the slowest log rate usable for modes.
  double band_top_at_least_hz = 0.5;
  // Frames at each end held at the nearest settled frame's mode: the zero-phase kernel's weight
  // outside ±this is below 1e-3 of its energy (the filter's full span would hold 20 s).
  double transient_energy = 1e-3;
  double vibration_hz = 5.0;              // "vibration" is the accelerometer above this
  double window_s = 2.0;                  // moving RMS window of the activity features
  double tilt_window_s = 4.0;             // window of the gravity-direction spread
  double gravity_time_constant_s = 20.0;  // accelerometer weight of the gravity estimate
  // Causal filters as the seed applied them (R's `filter`): every band-passed or smoothed signal
  // is then late by band_delay_s. The detector uses zero phase; this is for reproducing plots.
  bool causal = false;
};

struct ModeFeatures {
  SampleIndex imu;                               // the log's IMU samples
  std::vector<std::size_t> first_imu;            // per feature frame: its first IMU sample
  std::vector<double> t_s;                       // per frame: mean time of its samples
  double rate_hz = 0.0;                          // frame rate
  std::vector<Eigen::Vector3d> accel_mps2;       // frame means
  std::vector<Eigen::Vector3d> band_accel_mps2;  // the kick band, per axis
  std::vector<Eigen::Vector3d> band_gyro_radps;
  std::vector<double> magnitude_mps2;         // |a|
  std::vector<double> band_magnitude_mps2;    // |a| band-passed
  std::vector<double> smooth_magnitude_mps2;  // |a| low-passed
  std::vector<Eigen::Vector3d> gravity_dir;   // low-passed accel direction
  std::vector<double> accel_activity_mps2;    // moving RMS of |band_accel|
  std::vector<double> gyro_activity_radps;    // moving RMS of |band_gyro|
  std::vector<double> vibration_mps2;         // moving RMS of the accel above vibration_hz
  std::vector<double> tilt_spread_deg;        // angular spread of gravity_dir over tilt_window_s
  std::vector<double> forward_accel_mps2;     // linear acceleration along device +x
  std::vector<double> turn_rate_radps;        // |gyro| averaged over 1 s
  std::vector<unsigned char> transient;       // 1 where the band-pass depends on edge padding
  FirSpec band_spec;  // the filters as designed (fir1 parameters at the frame rate)
  FirSpec smooth_spec;
  bool causal = false;
  double band_delay_s = 0.0;   // 0: zero-phase
  double band_settle_s = 0.0;  // transient length at each end
  std::string unavailable;     // why the features are empty (e.g. a too slow log); "" otherwise

  [[nodiscard]] std::size_t size() const { return t_s.size(); }
};

// The slowest frame rate whose Nyquist band holds the filters: the band-pass's upper edge is held
// at 0.9 x Nyquist, which must reach `band_top_at_least_hz` (and lie above the low-pass).
[[nodiscard]] double slowest_feature_rate_hz(const ModeFeatureSettings& settings);

// Empty features (size 0) for a log with fewer IMU samples than one filter length, or sampled
// too slowly for the filters (then `unavailable` says what the rate allows).
[[nodiscard]] ModeFeatures compute_mode_features(const SensorLog& log,
                                                 const ModeFeatureSettings& settings = {});

}  // namespace divenav
