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
// The track becomes the one owner of these per-row series: they are moved out of the stage
// results, not copied (a 2-hour 100 Hz log has 0.7 million rows). After the call the grid's
// times and temperatures, the attitude estimate's orientation, heading and heading σ, the depth
// stage's depth, the mode detector's per-row modes and the dead reckoning's (or strapdown's)
// per-row position, covariance and speed are empty; every scalar and diagnostic of the stage
// results stays. A foot track keeps its own series (its rows before the first stance differ,
// and `process --platform foot` prints its loop-closure figures from them).
#include "modes/mode_detector.hpp"
#include "pipeline/attitude_stage.hpp"
#include "pipeline/depth_from_pressure.hpp"
#include "pipeline/position_stage.hpp"
#include "pipeline/sample_grid.hpp"
#include "pipeline/site.hpp"
#include "track/track.hpp"

namespace divenav {

[[nodiscard]] Track assemble_track(SampleGrid& grid, const Site& site, DepthEstimate& depth,
                                   AttitudeStageResult& attitude, ModeDetection& modes,
                                   PositionStageResult& position);

}  // namespace divenav
