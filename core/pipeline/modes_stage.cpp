#include "pipeline/modes_stage.hpp"

namespace divenav {

ModeDetection detect_grid_modes(const SampleGrid& grid, Platform platform, StageNotes& notes,
                                const LearnedModeClassifier* learned) {
  ModeDetection modes = detect_motion_modes(grid.samples, mode_settings_for(platform), learned);
  if (!modes.features.unavailable.empty()) {
    notes.warnings.push_back(grid.samples.source + ": " + modes.features.unavailable);
  }
  return modes;
}

}  // namespace divenav
