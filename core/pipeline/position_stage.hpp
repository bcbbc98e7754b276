#pragma once
// The position stage, one method per platform on the grid rows:
//  - diver: kick-speed dead reckoning with the surface fixes, smoothed
//    (position/diver_dead_reckoning.hpp; its states: stride, current, heading bias);
//  - vehicle: the seed's raw strapdown from the recorded initial state, second-order scheme
//    (§4.3.4; position/strapdown_integrator.hpp), no error model;
//  - foot: strapdown in a zero-velocity-update Kalman filter (position/foot_zupt.hpp), with the
//    log's sample timing and the attitude stage's absolute start heading.
#include <optional>

#include "modes/mode_detector.hpp"
#include "pipeline/attitude_stage.hpp"
#include "pipeline/depth_from_pressure.hpp"
#include "pipeline/process_settings.hpp"
#include "pipeline/sample_grid.hpp"
#include "pipeline/site.hpp"
#include "pipeline/stage_notes.hpp"
#include "position/diver_dead_reckoning.hpp"
#include "position/foot_zupt.hpp"
#include "position/strapdown_integrator.hpp"

namespace divenav {

// Exactly one of the three is set, the one of ProcessSettings::platform.
struct PositionStageResult {
  std::optional<DeadReckoningResult> diver;
  std::optional<StrapdownTrack> vehicle;
  std::optional<FootTrack> foot;
  StageNotes notes;
};

[[nodiscard]] PositionStageResult estimate_grid_position(const SampleGrid& grid, const Site& site,
                                                         const DepthEstimate& depth,
                                                         const AttitudeStageResult& attitude,
                                                         const ModeDetection& modes,
                                                         const ProcessSettings& settings);

// Each kick cycle's cadence over the rows it spans, from its start to the next cycle's.
[[nodiscard]] std::vector<double> cadence_per_row(const std::vector<double>& t_s,
                                                  const std::vector<KickCycle>& kicks);

}  // namespace divenav
