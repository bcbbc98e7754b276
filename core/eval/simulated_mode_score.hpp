#pragma once
// The motion-mode detector scored on one simulated scenario: simulate, calibrate the way
// `divenav process` does (gyro and accelerometer from rest), detect with the settings of the
// scenario's platform, compare with the truth. Truth kicks: the simulator's cycle counter for a
// diver, the number of pushes for a board.
#include <functional>
#include <vector>

#include "eval/mode_evaluation.hpp"
#include "io/platform.hpp"
#include "modes/mode_detector.hpp"
#include "sim/simulator.hpp"

namespace divenav {

class LearnedModeClassifier;

// A simulated log calibrated as `process` does, with its per-row truth.
struct SimulatedModeLog {
  SensorLog log;
  std::vector<MotionMode> truth_per_row;
  long truth_kicks = 0;
  Platform platform = Platform::diver;
};

[[nodiscard]] SimulatedModeLog simulate_mode_log(const SimulationSettings& settings);

struct ModeScoring {
  // Changes to the platform's settings (the benchmark's what-if options); none by default.
  std::function<void(ModeSettings&)> adjust;
  // The learned classifier instead of the rules (nullptr: the rules).
  const LearnedModeClassifier* classifier = nullptr;
};

[[nodiscard]] ModeScore score_simulated_modes(const SimulationSettings& settings,
                                              const ModeScoring& scoring = {});

}  // namespace divenav
