#include "eval/simulated_mode_score.hpp"

#include "calib/device_calibration.hpp"
#include "modes/mode_detector.hpp"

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

ModeScore score_simulated_modes(const SimulationSettings& settings) {
  const Simulation sim = simulate(settings);
  SensorLog log = sim.log;
  CalibrationSettings calibration;
  calibration.estimate_mag = false;
  calibration.measure_noise = false;
  apply_calibration(log, calibrate_device(log, calibration));
  const Platform platform =
      sim.scenario.platform == "vehicle" ? Platform::vehicle : Platform::diver;
  const ModeDetection detection = detect_motion_modes(log, mode_settings_for(platform));
  std::vector<MotionMode> truth;
  truth.reserve(sim.truth.states.size());
  for (const TruthState& state : sim.truth.states) truth.push_back(state.mode);
  return score_modes(truth, detection.mode_per_row, truth_kicks(sim),
                     static_cast<long>(detection.kicks.size()));
}

}  // namespace divenav
