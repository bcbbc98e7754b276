#include "pipeline/depth_from_pressure.hpp"

#include <algorithm>
#include <cmath>

namespace divenav {

namespace {

struct WindowStats {
  double median = NAN;
  double spread = 0.0;  // median absolute deviation, scaled to a σ
};

WindowStats surface_stats(const std::vector<double>& t_s, const std::vector<double>& pressure_hpa,
                          double window_s) {
  std::vector<double> values;
  for (std::size_t i = 0; i < t_s.size() && t_s[i] - t_s.front() <= window_s; ++i) {
    if (!std::isnan(pressure_hpa[i])) values.push_back(pressure_hpa[i]);
  }
  WindowStats stats;
  if (values.empty()) return stats;
  std::sort(values.begin(), values.end());
  stats.median = values[values.size() / 2];
  std::vector<double> deviations;
  for (const double v : values) deviations.push_back(std::abs(v - stats.median));
  std::sort(deviations.begin(), deviations.end());
  stats.spread = 1.4826 * deviations[deviations.size() / 2];
  return stats;
}

}  // namespace

DepthEstimate depth_from_pressure(const std::vector<double>& t_s,
                                  const std::vector<double>& pressure_hpa,
                                  const DepthSettings& settings) {
  DepthEstimate estimate;
  const WindowStats surface = surface_stats(t_s, pressure_hpa, settings.surface_window_s);
  estimate.surface_pressure_hpa = settings.surface_pressure_hpa.value_or(surface.median);
  if (std::isnan(estimate.surface_pressure_hpa)) {
    estimate.warnings.push_back("no pressure sample in the first " +
                                std::to_string(settings.surface_window_s) +
                                " s: surface pressure unknown, depth not estimated");
    estimate.depth_m.assign(t_s.size(), NAN);
    return estimate;
  }
  if (!settings.surface_pressure_hpa && estimate.surface_pressure_hpa > 1090.0) {
    estimate.warnings.push_back("pressure at the start is " +
                                std::to_string(estimate.surface_pressure_hpa) +
                                " hPa: the log seems to start under water, depths are relative "
                                "to the first sample (give --surface-pressure)");
  }
  const double hpa_per_m = water_density_kgpm3(settings.water) * settings.gravity_mps2 / 100.0;
  estimate.depth_m.resize(t_s.size());
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    estimate.depth_m[i] = (pressure_hpa[i] - estimate.surface_pressure_hpa) / hpa_per_m;
  }
  // Waves and the sensor both scatter the surface samples; that scatter is the depth's σ floor.
  estimate.depth_sigma_m = std::max(surface.spread, 0.01) / hpa_per_m;
  return estimate;
}

DepthEstimate estimate_depth(const SensorLog& rows, const DepthSettings& settings) {
  DepthEstimate estimate;
  if (rows.has_depth()) {
    estimate.depth_m = rows.depth_m;
    estimate.from_depth_column = true;
    return estimate;
  }
  if (!rows.has_pressure()) {
    estimate.not_estimated.push_back("depth: the log has no pressure or depth column");
    return estimate;
  }
  estimate = depth_from_pressure(rows.t_s, rows.pressure_hpa, settings);
  for (auto& w : estimate.warnings) w = rows.source + ": " + w;
  return estimate;
}

}  // namespace divenav
