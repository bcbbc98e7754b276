#include "pipeline/position_stage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/log_metadata.hpp"
#include "position/kick_speed_model.hpp"
#include "position/mounting_estimate.hpp"

namespace divenav {

std::vector<double> cadence_per_row(const std::vector<double>& t_s,
                                    const std::vector<KickCycle>& kicks) {
  std::vector<double> cadence(t_s.size(), 0.0);
  for (const KickCycle& kick : kicks) {
    auto i =
        static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.end(), kick.t_s) - t_s.begin());
    for (; i < t_s.size() && t_s[i] < kick.t_s + kick.period_s; ++i) cadence[i] = kick.cadence_hz;
  }
  return cadence;
}

namespace {

// Depth per row, NaN where (or when) unknown.
std::vector<double> depth_or_nan(const DepthEstimate& depth, std::size_t rows) {
  if (!depth.depth_m.empty()) return depth.depth_m;
  return std::vector<double>(rows, std::numeric_limits<double>::quiet_NaN());
}

// The device's yaw in its housing from the kicks' thrust axis (position/mounting_estimate.hpp),
// the dead reckoning's prior for its mounting state; without one, +x is the swim direction.
void take_mounting(const SensorLog& rows, const AttitudeStageResult& attitude,
                   const std::vector<double>& cadence_hz, DeadReckoningInput& input,
                   StageNotes& notes) {
  std::vector<bool> kicking(cadence_hz.size());
  for (std::size_t i = 0; i < cadence_hz.size(); ++i) kicking[i] = cadence_hz[i] > 0.0;
  MountingSettings settings;
  settings.timing = rows.sample_timing();
  std::string why;
  const std::optional<MountingEstimate> mounting =
      estimate_mounting(rows.t_s, attitude.estimate.device_to_enu, rows.accel_mps2, rows.gyro_radps,
                        kicking, settings, &why);
  if (!mounting) {
    notes.not_estimated.push_back(why + "; the device's +x is taken as the swim direction");
    return;
  }
  input.mount_yaw_deg = mounting->yaw_offset_deg;
  input.mount_yaw_sigma_deg = mounting->sigma_deg;
}

DeadReckoningResult reconstruct_diver(const SampleGrid& grid, const Site& site,
                                      const DepthEstimate& depth,
                                      const AttitudeStageResult& attitude,
                                      const ModeDetection& modes, const ProcessSettings& settings,
                                      StageNotes& notes) {
  const SensorLog& rows = grid.samples;
  const DeadReckoningSettings& dr = settings.dead_reckoning;
  DeadReckoningInput input;
  input.t_s = rows.t_s;
  input.heading_deg = attitude.estimate.heading_deg;
  input.heading_absolute = attitude.estimate.absolute_heading;
  input.heading_sigma_deg = attitude.estimate.heading_sigma_deg;
  input.compass_sigma_deg = attitude.compass_heading_sigma_deg;
  input.compass_uncalibrated = attitude.compass_uncalibrated;
  const std::vector<double> cadence_hz = cadence_per_row(rows.t_s, modes.kicks);
  input.speed_per_stride = horizontal_speed_per_stride(
      rows.t_s, cadence_hz, depth_or_nan(depth, rows.size()), dr.stride_m, KickSpeedSettings{});
  take_mounting(rows, attitude, cadence_hz, input, notes);
  input.fixes = site.local_fixes();
  if (input.fixes.size() < 2 && !settings.current_given) {
    notes.warnings.push_back(
        "fewer than two GPS fixes: water current cannot be estimated; its prior (" +
        std::to_string(dr.current_sigma_mps) + " m/s 1σ) widens the ellipses");
  }
  DeadReckoningResult result = reconstruct_dive(input, dr);
  for (const auto& w : result.warnings) notes.warnings.push_back(w);
  return result;
}

StrapdownTrack reconstruct_vehicle(const SampleGrid& grid, const Site& site,
                                   const AttitudeStageResult& attitude, StageNotes& notes) {
  const SensorLog& rows = grid.samples;
  StrapdownSettings settings;
  settings.latitude_deg = site.latitude_deg;
  notes.not_estimated.push_back("position uncertainty: raw strapdown has no error model here");
  return integrate_strapdown(
      rows.t_s, attitude.estimate.device_to_enu, rows.accel_mps2,
      metadata_vector(rows, "initial_velocity_enu_mps").value_or(Eigen::Vector3d::Zero()),
      metadata_vector(rows, "initial_position_enu_m").value_or(Eigen::Vector3d::Zero()), settings);
}

FootTrack reconstruct_foot(const SampleGrid& grid, const Site& site,
                           const AttitudeStageResult& attitude) {
  const SensorLog& rows = grid.samples;
  FootSettings settings;
  settings.latitude_deg = site.latitude_deg;
  settings.timing = rows.sample_timing();
  if (attitude.estimate.absolute_heading) {
    settings.initial_heading_deg = attitude.estimate.heading_deg.front();
    settings.initial_heading_sigma_deg = std::max(1.0, attitude.estimate.heading_sigma_deg.front());
  }
  return reconstruct_foot_track(rows, settings);
}

}  // namespace

PositionStageResult estimate_grid_position(const SampleGrid& grid, const Site& site,
                                           const DepthEstimate& depth,
                                           const AttitudeStageResult& attitude,
                                           const ModeDetection& modes,
                                           const ProcessSettings& settings) {
  PositionStageResult result;
  switch (settings.platform) {
    case Platform::diver:
      result.diver = reconstruct_diver(grid, site, depth, attitude, modes, settings, result.notes);
      break;
    case Platform::vehicle:
      result.vehicle = reconstruct_vehicle(grid, site, attitude, result.notes);
      break;
    case Platform::foot:
      result.foot = reconstruct_foot(grid, site, attitude);
      break;
  }
  return result;
}

}  // namespace divenav
