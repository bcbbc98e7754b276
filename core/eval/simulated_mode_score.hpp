#pragma once
// The motion-mode detector scored on one simulated scenario: simulate, calibrate the way
// `divenav process` does (gyro and accelerometer from rest), detect with the settings of the
// scenario's platform, compare with the truth. Truth kicks: the simulator's cycle counter for a
// diver, the number of pushes for a board.
#include "eval/mode_evaluation.hpp"
#include "sim/simulator.hpp"

namespace divenav {

[[nodiscard]] ModeScore score_simulated_modes(const SimulationSettings& settings);

}  // namespace divenav
