#include "pipeline/track_assembly.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "math/rotation.hpp"

namespace divenav {
namespace {

// Moves `from` into `to` and leaves `from` empty with its memory released.
template <typename T>
void move_series(std::vector<T>& from, std::vector<T>& to) {
  to = std::move(from);
  std::vector<T>().swap(from);
}

// Moved before Track::resize fills the columns no stage gave, so that no column is allocated
// twice.
void move_position_series(PositionStageResult& position, Track& track) {
  if (position.diver) {
    move_series(position.diver->cov_en_m2, track.cov_en_m2);
    move_series(position.diver->speed_mps, track.speed_mps);
  }
  if (position.vehicle) move_series(position.vehicle->position_m, track.position_enu_m);
}

void take_diver(DeadReckoningResult& dr, Track& track) {
  for (std::size_t i = 0; i < track.size(); ++i) {
    const double up = std::isnan(track.depth_m[i]) ? 0.0 : -track.depth_m[i];
    track.position_enu_m[i] = {dr.position_en_m[i].x(), dr.position_en_m[i].y(), up};
  }
  std::vector<Eigen::Vector2d>().swap(dr.position_en_m);  // the track's 3-D position has it
}

void take_vehicle(const StrapdownTrack& strapdown, Track& track) {
  for (std::size_t i = 0; i < track.size(); ++i) {
    track.speed_mps[i] = strapdown.velocity_mps[i].head<2>().norm();
    if (std::isnan(track.depth_m[i])) track.depth_m[i] = -track.position_enu_m[i].z();
  }
}

void take_foot(const FootTrack& foot, Track& track) {
  const std::size_t first = std::min(foot.first_row, foot.size() - 1);
  for (std::size_t i = 0; i < track.size(); ++i) {
    const std::size_t row = std::max(i, first);
    track.position_enu_m[i] = foot.position_m[row];
    track.device_to_enu[i] = foot.device_to_enu[row];
    track.heading_deg[i] = heading_deg(foot.device_to_enu[row]);
    track.cov_en_m2[i] = foot.covariance_en_m2[row];
    track.speed_mps[i] = foot.velocity_mps[row].head<2>().norm();
    track.mode[i] = foot.stance[row] ? MotionMode::rest : MotionMode::kick;
    if (std::isnan(track.depth_m[i])) track.depth_m[i] = -foot.position_m[row].z();
  }
}

}  // namespace

Track assemble_track(SampleGrid& grid, const Site& site, DepthEstimate& depth,
                     AttitudeStageResult& attitude, ModeDetection& modes,
                     PositionStageResult& position) {
  SensorLog& rows = grid.samples;
  const std::size_t row_count = rows.size();
  Track track;
  move_series(rows.t_s, track.t_s);
  if (rows.has_temperature()) move_series(rows.temp_c, track.temp_c);
  if (site.georeference) track.origin = site.georeference->origin();
  if (!depth.depth_m.empty()) move_series(depth.depth_m, track.depth_m);
  AttitudeEstimate& estimate = attitude.estimate;
  move_series(estimate.device_to_enu, track.device_to_enu);
  move_series(estimate.heading_deg, track.heading_deg);
  move_series(estimate.heading_sigma_deg, track.heading_sigma_deg);
  move_series(modes.mode_per_row, track.mode);
  move_position_series(position, track);
  track.resize(row_count);  // the columns no stage gave: NaN, zero or unknown
  if (position.diver) take_diver(*position.diver, track);
  if (position.vehicle) take_vehicle(*position.vehicle, track);
  if (position.foot) take_foot(*position.foot, track);
  return track;
}

}  // namespace divenav
