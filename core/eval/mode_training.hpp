#pragma once
// The learned mode classifier's training frames: simulated logs calibrated as `process` does
// (simulated_mode_score.hpp), their mode features computed with the platform's settings, and
// every `frame_stride`-th frame kept with its true mode (neighbouring frames at 20 Hz are nearly
// the same; the stride keeps the forest's training fast). A frame's truth is that of its middle
// IMU sample.
#include <cstddef>

#include "modes/learned_mode_classifier.hpp"
#include "sim/simulator.hpp"

namespace divenav {

// Appends the frames of one simulated run to `set`; returns how many were added.
std::size_t add_training_frames(const SimulationSettings& settings, std::size_t frame_stride,
                                ModeTrainingSet& set);

}  // namespace divenav
