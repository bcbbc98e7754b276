#include "pipeline/track_assembly.hpp"

#include <algorithm>
#include <cmath>

#include "math/rotation.hpp"

namespace divenav {
namespace {

void take_diver(const DeadReckoningResult& dr, Track& track) {
  for (std::size_t i = 0; i < track.size(); ++i) {
    const double up = std::isnan(track.depth_m[i]) ? 0.0 : -track.depth_m[i];
    track.position_enu_m[i] = {dr.position_en_m[i].x(), dr.position_en_m[i].y(), up};
    track.cov_en_m2[i] = dr.cov_en_m2[i];
    track.speed_mps[i] = dr.speed_mps[i];
  }
}

void take_vehicle(const StrapdownTrack& strapdown, Track& track) {
  for (std::size_t i = 0; i < track.size(); ++i) {
    track.position_enu_m[i] = strapdown.position_m[i];
    track.speed_mps[i] = strapdown.velocity_mps[i].head<2>().norm();
    if (std::isnan(track.depth_m[i])) track.depth_m[i] = -strapdown.position_m[i].z();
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

Track assemble_track(const SampleGrid& grid, const Site& site, const DepthEstimate& depth,
                     const AttitudeStageResult& attitude, const ModeDetection& modes,
                     const PositionStageResult& position) {
  const SensorLog& rows = grid.samples;
  Track track;
  track.resize(rows.size());
  track.t_s = rows.t_s;
  if (rows.has_temperature()) track.temp_c = rows.temp_c;
  if (site.georeference) track.origin = site.georeference->origin();
  if (!depth.depth_m.empty()) track.depth_m = depth.depth_m;
  track.device_to_enu = attitude.estimate.device_to_enu;
  track.heading_deg = attitude.estimate.heading_deg;
  track.heading_sigma_deg = attitude.estimate.heading_sigma_deg;
  track.mode = modes.mode_per_row;
  if (position.diver) take_diver(*position.diver, track);
  if (position.vehicle) take_vehicle(*position.vehicle, track);
  if (position.foot) take_foot(*position.foot, track);
  return track;
}

}  // namespace divenav
