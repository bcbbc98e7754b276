#pragma once
// Kick (stroke) cycles: during kicking the band-passed gyroscope (or accelerometer) is projected
// on its principal axis (a fin kick pitches the body about one axis), and
// every upward crossing of a hysteresis band around zero starts a cycle (a Schmitt trigger: the
// signal must go below -h and then above +h, h a fraction of the local RMS, so noise cannot
// count twice). Cadence is the input of the pedometry speed model: speed = stride × cadence.
#include <cstddef>
#include <vector>

#include "modes/mode_features.hpp"
#include "modes/motion_mode.hpp"

namespace divenav {

struct KickCycle {
  double t_s = 0.0;             // start of the cycle (interpolated upward crossing)
  double period_s = 0.0;        // to the start of the next cycle
  double cadence_hz = 0.0;      // 1 / period
  double amplitude_mps2 = 0.0;  // half the peak-to-peak of the accelerometer's principal-axis
                                // projection within the cycle
};

enum class CycleSignal { gyro, accel };

struct KickCycleSettings {
  // What is projected: the band-passed gyroscope (a fin kick pitches the body, a stride swings
  // the foot: one clean oscillation per cycle) or the band-passed accelerometer (impacts add
  // crossings within a stride). The amplitude is always the accelerometer's.
  CycleSignal signal = CycleSignal::gyro;
  double hysteresis = 0.35;    // h as a fraction of the local RMS of the projected signal
  double rms_window_s = 4.0;   // window of that RMS and of the principal axis
  double edge_margin_s = 0.0;  // cycles may start this far outside a kick run
  double min_period_s = 0.4;   // fin kicks (0.3–1.5 Hz) and steps: 0.4–3.5 s
  double max_period_s = 3.5;
};

// Cycles whose start lies in a kick run (widened by edge_margin_s). The last cycle of a run ends at
// the run's end (its period is that of the previous cycle).
[[nodiscard]] std::vector<KickCycle> detect_kick_cycles(const ModeFeatures& features,
                                                        const std::vector<MotionMode>& frame_modes,
                                                        const KickCycleSettings& settings = {});

}  // namespace divenav
