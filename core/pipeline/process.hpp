#pragma once
// `divenav process`: a log in, a track and a summary out, stage by stage (docs/architecture.md
// has the picture). Every stage takes the shared sample grid and returns its own result:
//   calibrate (calib/navigation_calibration)  → NavigationCalibration
//   grid      (pipeline/sample_grid)          → SampleGrid: the calibrated IMU rows, one indexing
//   site      (pipeline/site)                 → Site: fixes, local frame, gravity
//   depth     (pipeline/depth_from_pressure)  → DepthEstimate
//   attitude  (pipeline/attitude_stage)       → AttitudeStageResult: orientation, heading σ
//   modes     (pipeline/modes_stage)          → ModeDetection: features, modes, kick cycles
//   position  (pipeline/position_stage)       → PositionStageResult: dead reckoning, strapdown
//                                               or foot track
//   track     (pipeline/track_assembly)       → Track; then the summary (pipeline/dive_summary)
// ProcessResult keeps every stage's result, so nothing downstream (the CLI, the window)
// computes any of it again.
#include <atomic>
#include <memory>

#include "attitude/attitude_estimate.hpp"
#include "calib/navigation_calibration.hpp"
#include "io/sensor_log.hpp"
#include "modes/mode_detector.hpp"
#include "pipeline/attitude_stage.hpp"
#include "pipeline/depth_from_pressure.hpp"
#include "pipeline/dive_summary.hpp"
#include "pipeline/position_stage.hpp"
#include "pipeline/process_settings.hpp"
#include "pipeline/site.hpp"
#include "track/track.hpp"

namespace divenav {

// The per-row series have one owner, `track`: assemble_track moves them out of the stage results
// (pipeline/track_assembly.hpp lists which), so the stage results below hold what is not per row
// — σ, states, diagnostics, kick cycles, the mode features at their frame rate.
struct ProcessResult {
  Track track;  // one row per grid row: time, position, depth, orientation, heading and its σ,
                // mode, east/north covariance, speed, temperature
  DiveSummary summary;
  NavigationCalibration calibration;  // what was applied to the grid
  Site site;
  DepthEstimate depth;           // its σ and notes (the depth itself: track.depth_m)
  AttitudeStageResult attitude;  // compass σ, noise, bias, rest, per-row aiding flags
  ModeDetection modes;           // kick cycles, the features and per-frame modes
  PositionStageResult position;  // the platform's dead-reckoning states (the foot's whole track)
  // Every attitude method's heading, when ProcessSettings::compare_headings (=
  // attitude.comparison).
  std::shared_ptr<const HeadingComparison> headings;
};

// Throws InputError for a log that cannot be processed; ProcessCancelled when `cancel` is set.
[[nodiscard]] ProcessResult process_log(const SensorLog& log, const ProcessSettings& settings,
                                        const ProgressCallback& progress = {},
                                        const std::atomic<bool>* cancel = nullptr);

struct ProcessCancelled : std::exception {
  [[nodiscard]] const char* what() const noexcept override { return "processing cancelled"; }
};

}  // namespace divenav
