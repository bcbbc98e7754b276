#pragma once
// summary.json (docs/formats.md): the figures a diver asks first, and what could not be estimated.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geo/georeference.hpp"
#include "track/track.hpp"

namespace divenav {

struct DiveSummary {
  std::string source;
  std::string platform;
  double duration_s = 0.0;
  double distance_m = 0.0;  // horizontal path length
  double max_depth_m = 0.0;
  std::size_t kicks = 0;
  Eigen::Vector3d final_position_enu_m = Eigen::Vector3d::Zero();
  std::optional<LatLon> final_lat_lon;
  std::optional<LatLon> origin;
  ErrorEllipse final_ellipse;
  std::optional<double> stride_m;
  std::optional<double> stride_sigma_m;
  // The dead reckoning's stride at the start and end of the dive and its prior (the fixes moved
  // it when the posterior differs from the prior).
  std::optional<Eigen::Vector2d> stride_start_m;  // value, sigma
  std::optional<Eigen::Vector2d> stride_end_m;
  std::optional<Eigen::Vector2d> stride_prior_m;
  std::optional<Eigen::Vector2d> current_en_mps;
  std::optional<Eigen::Vector2d> current_sigma_en_mps;
  // The dead reckoning's heading bias (rotation of the compass track onto the fixes), smoothed.
  std::optional<double> heading_bias_deg;
  std::optional<double> heading_bias_sigma_deg;
  // The device's yaw in its housing (travel heading = device heading + this), smoothed, and the
  // kicks' thrust-axis estimate it started from; unset when the kicks did not show it.
  std::optional<double> mount_yaw_deg;
  std::optional<double> mount_yaw_sigma_deg;
  std::optional<double> mount_yaw_from_kicks_deg;
  std::optional<double> mount_yaw_from_kicks_sigma_deg;
  std::optional<double> depth_sigma_m;    // 1σ of depth from pressure (surface pressure, noise)
  std::optional<double> declination_deg;  // the one applied to the headings
  std::string declination_source;         // "given", "wmm2025", "none"
  std::string declination_detail;         // where and when the model was evaluated
  std::string modes_classifier = "rules";  // "rules" or "learned: FILE"
  std::vector<std::string> warnings;
  std::vector<std::string> not_estimated;  // e.g. "depth: the log has no pressure sensor"
};

// Fills duration, distance, max depth, final position and ellipse from the track.
void summarise_track(const Track& track, DiveSummary& summary);

[[nodiscard]] std::string summary_json(const DiveSummary& summary);

}  // namespace divenav
