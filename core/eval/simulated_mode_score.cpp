#include "eval/simulated_mode_score.hpp"

#include "calib/device_calibration.hpp"
#include "modes/learned_mode_classifier.hpp"

namespace divenav {
namespace {

long truth_kicks(const Simulation& sim) {
  const auto& states = sim.truth.states;
  if (sim.scenario.platform == "diver") return states.back().kick_count - states.front().kick_count;
  long pushes = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    pushes +=
        states[i].mode == MotionMode::kick && (i == 0 || states[i - 1].mode != MotionMode::kick);
  }
  return pushes;
}

}  // namespace

SimulatedModeLog simulate_mode_log(const SimulationSettings& settings) {
  const Simulation sim = simulate(settings);
  SimulatedModeLog out;
  out.log = sim.log;
  CalibrationSettings calibration;
  calibration.estimate_mag = false;
  calibration.measure_noise = false;
  apply_calibration(out.log, calibrate_device(out.log, calibration));
  out.platform = sim.scenario.platform == "vehicle" ? Platform::vehicle : Platform::diver;
  out.truth_per_row.reserve(sim.truth.states.size());
  for (const TruthState& state : sim.truth.states) out.truth_per_row.push_back(state.mode);
  out.truth_kicks = truth_kicks(sim);
  return out;
}

ModeScore score_simulated_modes(const SimulationSettings& settings, const ModeScoring& scoring) {
  const SimulatedModeLog run = simulate_mode_log(settings);
  ModeSettings modes = mode_settings_for(run.platform);
  if (scoring.adjust) scoring.adjust(modes);
  const ModeDetection detection = detect_motion_modes(run.log, modes, scoring.classifier);
  return score_modes(run.truth_per_row, detection.mode_per_row, run.truth_kicks,
                     static_cast<long>(detection.kicks.size()));
}

}  // namespace divenav
