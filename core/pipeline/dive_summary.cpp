#include "pipeline/dive_summary.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace divenav {

void summarise_track(const Track& track, DiveSummary& summary) {
  if (track.size() == 0) return;
  summary.duration_s = track.t_s.back() - track.t_s.front();
  summary.distance_m = 0.0;
  for (std::size_t i = 1; i < track.size(); ++i) {
    summary.distance_m += (track.position_enu_m[i] - track.position_enu_m[i - 1]).head<2>().norm();
  }
  summary.max_depth_m = NAN;  // unknown without pressure: written as null, never as 0 m
  for (const double depth : track.depth_m) {
    if (!std::isnan(depth)) summary.max_depth_m = std::isnan(summary.max_depth_m) ? depth : std::max(summary.max_depth_m, depth);
  }
  summary.final_position_enu_m = track.position_enu_m.back();
  summary.final_ellipse = ellipse_95(track.cov_en_m2.back());
  summary.origin = track.origin;
  if (track.origin) {
    const Georeference georeference(track.origin->lat_deg, track.origin->lon_deg);
    summary.final_lat_lon = georeference.to_lat_lon(summary.final_position_enu_m.x(),
                                                    summary.final_position_enu_m.y());
  }
}

std::string summary_json(const DiveSummary& s) {
  nlohmann::json json = {
      {"source", s.source},
      {"platform", s.platform},
      {"duration_s", s.duration_s},
      {"distance_m", s.distance_m},
      {"max_depth_m", std::isnan(s.max_depth_m) ? nlohmann::json(nullptr) : nlohmann::json(s.max_depth_m)},
      {"kicks", s.kicks},
      {"modes_classifier", s.modes_classifier},
      {"final_position",
       {{"east_m", s.final_position_enu_m.x()},
        {"north_m", s.final_position_enu_m.y()},
        {"up_m", s.final_position_enu_m.z()}}},
      {"final_ellipse_95",
       {{"semi_major_m", s.final_ellipse.semi_major_m},
        {"semi_minor_m", s.final_ellipse.semi_minor_m},
        {"major_axis_heading_deg", s.final_ellipse.major_axis_heading_deg}}},
      {"warnings", s.warnings},
      {"not_estimated", s.not_estimated}};
  if (s.final_lat_lon) {
    json["final_position"]["lat"] = s.final_lat_lon->lat_deg;
    json["final_position"]["lon"] = s.final_lat_lon->lon_deg;
  }
  if (s.origin) json["origin"] = {{"lat", s.origin->lat_deg}, {"lon", s.origin->lon_deg}};
  if (s.declination_deg) {
    json["declination"] = {{"value_deg", *s.declination_deg}, {"source", s.declination_source},
                           {"detail", s.declination_detail}};
  }
  if (s.stride_m) json["stride_m"] = {{"value", *s.stride_m}, {"sigma", s.stride_sigma_m.value_or(0.0)}};
  const auto pair = [&json](const char* key, const std::optional<Eigen::Vector2d>& v) {
    if (v && json.contains("stride_m")) {
      json["stride_m"][key] = (*v)(0);
      json["stride_m"][std::string(key) + "_sigma"] = (*v)(1);
    }
  };
  pair("start", s.stride_start_m);
  pair("end", s.stride_end_m);
  pair("prior", s.stride_prior_m);
  if (s.current_en_mps) {
    json["current_mps"] = {{"east", s.current_en_mps->x()},
                           {"north", s.current_en_mps->y()},
                           {"sigma_east", s.current_sigma_en_mps->x()},
                           {"sigma_north", s.current_sigma_en_mps->y()}};
  }
  if (s.heading_bias_deg) {
    json["heading_bias_deg"] = {{"value", *s.heading_bias_deg},
                                {"sigma", s.heading_bias_sigma_deg.value_or(0.0)}};
  }
  if (s.mount_yaw_deg) {
    json["mounting_yaw_deg"] = {{"value", *s.mount_yaw_deg},
                                {"sigma", s.mount_yaw_sigma_deg.value_or(0.0)},
                                {"from_kicks", s.mount_yaw_from_kicks_deg.value_or(0.0)},
                                {"from_kicks_sigma", s.mount_yaw_from_kicks_sigma_deg.value_or(0.0)}};
  }
  if (s.depth_sigma_m) json["depth_sigma_m"] = *s.depth_sigma_m;
  return json.dump(2) + "\n";
}

}  // namespace divenav
