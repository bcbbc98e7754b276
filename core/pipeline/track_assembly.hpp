#pragma once
// The track (one row per grid row) from the stages' results, each column from one place:
//   t, temperature        the grid
//   depth                 the depth stage; where unknown, the vehicle's or foot's own vertical
//   orientation, heading  the attitude stage; for a foot, the ZUPT filter's (aided by every
//                         stance, better than the attitude stage's for a swinging foot)
//   heading σ             the attitude stage
//   mode                  the mode detector; for a foot, stance (rest) and swing (kick)
//   position, covariance, the position stage (rows of a foot track before its first stance
//   speed                 take its first estimate)
#include "modes/mode_detector.hpp"
#include "pipeline/attitude_stage.hpp"
#include "pipeline/depth_from_pressure.hpp"
#include "pipeline/position_stage.hpp"
#include "pipeline/sample_grid.hpp"
#include "pipeline/site.hpp"
#include "track/track.hpp"

namespace divenav {

[[nodiscard]] Track assemble_track(const SampleGrid& grid, const Site& site,
                                   const DepthEstimate& depth, const AttitudeStageResult& attitude,
                                   const ModeDetection& modes, const PositionStageResult& position);

}  // namespace divenav
