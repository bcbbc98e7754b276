#pragma once
// The modes stage: per grid row the motion mode (rest / kick / glide / unknown), the kick cycles
// and the features they were found on, with the settings of the platform that carried the
// device (modes/mode_detector.hpp). The grid is calibrated, which the glide feature needs (it
// integrates the gyroscope over seconds). A log sampled too slowly for the features gets none,
// and a warning says so.
#include "io/platform.hpp"
#include "modes/mode_detector.hpp"
#include "pipeline/sample_grid.hpp"
#include "pipeline/stage_notes.hpp"

namespace divenav {

// `learned`: the learned classifier instead of the rules (nullptr: the rules).
[[nodiscard]] ModeDetection detect_grid_modes(const SampleGrid& grid, Platform platform,
                                              StageNotes& notes,
                                              const LearnedModeClassifier* learned = nullptr);

}  // namespace divenav
