#pragma once
// Per-sample motion modes (rest / kick / glide / unknown) and the diver's kick cycles, from the
// features of mode_features.hpp. Rules, each with a physical reason:
//  - unknown: the gravity direction swings by more than `unknown_tilt_deg` within 10 s — the
//    device is being re-oriented (the surface figure-eight, a turn on the spot), not propelled;
//  - kick: activity in the kick band (mode_features.hpp) above `kick_on_mps2`, kept until it
//    falls below `kick_off_mps2` (hysteresis), with the body turning (gyroscope): fin kicks,
//    pushes of a board, steps; a diver's kick runs lead their oscillation a little; inside a kick
//    run, frames below `kick_pause_fraction` of the local kicking level are pauses (kicks in
//    bursts with short glides between them);
//  - glide: no propulsion but still moving: a rolling board vibrates (above 5 Hz); a diver
//    coasts after kicking while the water's drag slows the body (`glide_*` settings);
//  - rest: none of these.
// Runs shorter than the minimum durations are merged into their neighbours, so modes do not
// flicker. Rows where the IMU did not sample take the mode of the IMU sample before them.
// The log should be calibrated first (apply_calibration): the glide feature integrates the
// gyroscope over seconds, and a phone-grade bias would tilt its gravity estimate.
#include <cstddef>
#include <string_view>
#include <vector>

#include "io/platform.hpp"
#include "io/sensor_log.hpp"
#include "modes/kick_cycles.hpp"
#include "modes/mode_features.hpp"
#include "modes/motion_mode.hpp"

namespace divenav {

struct ModeSettings {
  Platform platform = Platform::diver;
  ModeFeatureSettings features;
  double unknown_tilt_deg = 15.0;
  double kick_on_mps2 = 0.13;   // accel_activity to enter kick
  double kick_off_mps2 = 0.08;  // and to leave it
  // A kick also turns the body (pitch, roll): the band-passed gyroscope's activity must exceed
  // this. A swell's slow rocking adds harmonics to the accelerometer (g (1 - cos θ) at twice its
  // frequency) inside the kick band, but its rotation rate stays below the band.
  double kick_gyro_on_radps = 0.04;
  // Vehicle (a pushed board): a push is forward acceleration above `push_on_mps2` (0.5 s mean),
  // rolling vibrates above `vibration_on_mps2`, and turning on the spot (rotation faster than
  // `turn_on_radps`) is neither.
  double push_on_mps2 = 0.25;
  double vibration_on_mps2 = 0.03;
  double turn_on_radps = 0.3;
  double kick_edge_fraction = 0.75;   // kick runs end where activity crosses this x their level
  double kick_edge_window_s = 8.0;    // the level: median activity this far inside the run edge
  double kick_pause_fraction = 0.65;  // a pause inside a kick run: activity below this x level
  double kick_lead_s = 0.4;           // diver: kick runs moved earlier by this (mode_detector.cpp)
  // Diver glide (see mode_detector.cpp): the mean forward deceleration `glide_probe_s` ± 1 s
  // into a quiet stretch after kicking decides coast (above `glide_decel_mps2`) or stop; a coast
  // then lasts until the deceleration stays below `glide_end_decel_mps2` for `glide_settle_s`,
  // at most `max_glide_s`. A coast also keeps at least `glide_shape_ratio` of the deceleration
  // of its first 2 s at the probe (a stop brakes within a second).
  double glide_probe_s = 4.4;  // 4 s after the kicking's end as found, which now leads by 0.4 s
  double glide_decel_mps2 = 0.022;
  double glide_end_decel_mps2 = 0.01;
  double glide_settle_s = 2.0;
  double glide_shape_ratio = 0.2;  // e^(-3.4 s / τ) for a coast's τ = 2.1 s (mode_detector.cpp)
  double max_glide_s = 15.0;
  double min_kick_s = 2.0;  // shortest runs kept; shorter ones join their neighbours
  double min_rest_s = 3.0;
  double min_glide_s = 1.5;
  double min_unknown_s = 5.0;
  KickCycleSettings cycles;
};

// The defaults above are the diver's; these are the ones of each platform (shorter minimum
// durations for a board's 0.8 s pushes).
[[nodiscard]] ModeSettings mode_settings_for(Platform platform);

struct ModeDetection {
  std::vector<MotionMode> mode_per_row;    // one per log row
  std::vector<KickCycle> kicks;            // each detected kick cycle, in time order
  ModeFeatures features;                   // what the decisions were made on (for plots)
  std::vector<MotionMode> mode_per_frame;  // the decisions at the feature rate

  [[nodiscard]] std::size_t count(MotionMode mode) const;
};

class LearnedModeClassifier;

// With a learned classifier (learned_mode_classifier.hpp) a diver's or walker's frames are
// labelled by it instead of the rules; the end-hold, the minimum durations and the kick cycles
// are the same. A vehicle always uses its rules.
[[nodiscard]] ModeDetection detect_motion_modes(const SensorLog& log,
                                                const ModeSettings& settings = {},
                                                const LearnedModeClassifier* learned = nullptr);

}  // namespace divenav
