#pragma once
// Depth from absolute pressure (seed eq. 5): p = p_surface + ρ g h, so h = (p − p_surface)/(ρ g).
// The surface pressure is taken from the log's first surface samples; its uncertainty and the
// sensor noise give the depth's σ.
#include <optional>
#include <string>
#include <vector>

#include "geo/earth_model.hpp"
#include "io/sensor_log.hpp"

namespace divenav {

struct DepthSettings {
  Water water = Water::sea;
  std::optional<double> surface_pressure_hpa;  // measured at the surface; default: from the log
  double surface_window_s = 10.0;              // first seconds of the log taken as "at the surface"
  double gravity_mps2 = kStandardGravity_mps2;  // set from the site by the caller
};

struct DepthEstimate {
  std::vector<double> depth_m;  // NaN where no pressure; empty when the log has neither column
  double surface_pressure_hpa = 0.0;
  double depth_sigma_m = 0.0;      // 1σ from the surface-pressure estimate and sensor noise
  bool from_depth_column = false;  // the log's own depth column, taken as it is (σ unknown: 0)
  std::vector<std::string> warnings;
  std::vector<std::string> not_estimated;
};

// `pressure_hpa` is on the processing grid (NaN = unknown).
[[nodiscard]] DepthEstimate depth_from_pressure(const std::vector<double>& t_s,
                                                const std::vector<double>& pressure_hpa,
                                                const DepthSettings& settings);

// The depth stage: the rows' own depth column when they have one, else depth from their pressure;
// without either, an empty estimate that says so. Warnings name `rows.source`.
[[nodiscard]] DepthEstimate estimate_depth(const SensorLog& rows, const DepthSettings& settings);

}  // namespace divenav
