#include "pipeline/modes_stage.hpp"

namespace divenav {

ModeDetection detect_grid_modes(const SampleGrid& grid, Platform platform, StageNotes& notes,
                                const LearnedModeClassifier* learned) {
  ModeDetection modes = detect_motion_modes(grid.samples, mode_settings_for(platform), learned);
  // On the grid every row is an IMU sample: the features' sample index (the log row of each
  // sample, mode_features.hpp) is the identity, one more indexing of the rows. It is not kept
  // (two numbers per row: 17 MB on a 2-hour 100 Hz log, held through the position stage).
  modes.features.imu = SampleIndex{};
  if (!modes.features.unavailable.empty()) {
    notes.warnings.push_back(grid.samples.source + ": " + modes.features.unavailable);
  }
  return modes;
}

}  // namespace divenav
