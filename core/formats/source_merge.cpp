#include "formats/source_merge.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "io/input_error.hpp"
#include "pipeline/depth_from_pressure.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kComputerFixSigmaM = 10.0;  // entry/exit positions of a watch's GPS
constexpr double kMinOverlapS = 60.0;

// Linear interpolation of (t, v) at `t`; NaN outside or where a neighbour is NaN.
double interpolate_at(const std::vector<double>& t, const std::vector<double>& v, double at) {
  if (t.empty() || at < t.front() || at > t.back()) return kNaN;
  const auto it = std::lower_bound(t.begin(), t.end(), at);
  const std::size_t hi = static_cast<std::size_t>(it - t.begin());
  if (hi == 0) return v[0];
  const std::size_t lo = hi - 1;
  const double w = t[hi] > t[lo] ? (at - t[lo]) / (t[hi] - t[lo]) : 0.0;
  return (1.0 - w) * v[lo] + w * v[hi];
}

// The series without NaN values (pressure depth has NaN between barometer samples).
void drop_missing(const std::vector<double>& t, const std::vector<double>& v,
                  std::vector<double>& t_out, std::vector<double>& v_out) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isnan(v[i]) && (t_out.empty() || t[i] > t_out.back())) {
      t_out.push_back(t[i]);
      v_out.push_back(v[i]);
    }
  }
}

// Pearson correlation of reference(g) and other(g - lag) over the grid where both exist.
double correlation_at(const std::vector<double>& grid, const std::vector<double>& reference,
                      const std::vector<double>& other_t, const std::vector<double>& other_v,
                      double lag_s, double min_overlap_s, double grid_s) {
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double y = interpolate_at(other_t, other_v, grid[i] - lag_s);
    if (std::isnan(y) || std::isnan(reference[i])) continue;
    const double x = reference[i];
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    syy += y * y;
    sxy += x * y;
  }
  if (n * grid_s < min_overlap_s) return -1.0;
  const double vx = sxx - sx * sx / n;
  const double vy = syy - sy * sy / n;
  if (vx <= 0.0 || vy <= 0.0) return -1.0;
  return (sxy - sx * sy / n) / std::sqrt(vx * vy);
}

std::vector<double> imu_depth(const SensorLog& log) {
  if (log.has_depth()) return log.depth_m;
  if (log.has_pressure())
    return depth_from_pressure(log.t_s, log.pressure_hpa, DepthSettings{}).depth_m;
  return {};
}

std::optional<double> given_offset(const MergeSettings& settings, const std::string& source) {
  for (const std::string& key : {source, std::filesystem::path(source).filename().string()}) {
    const auto it = settings.given_offsets_s.find(key);
    if (it != settings.given_offsets_s.end()) return it->second;
  }
  return std::nullopt;
}

SourceAlignment align(const SensorLog& imu, std::optional<double> imu_start, const DiveFile& file,
                      const DiveRecord& dive, const MergeSettings& settings, double& nominal_s) {
  SourceAlignment alignment;
  alignment.source = file.source;
  const bool clocks_known = imu_start && dive.start_utc_s;
  nominal_s = clocks_known ? *dive.start_utc_s - *imu_start : 0.0;
  if (const auto given = given_offset(settings, file.source)) {
    alignment.clock_offset_s = *given;
    alignment.given = true;
    return alignment;
  }
  std::vector<double> ref_t, ref_v, dc_t, dc_v, all_t, all_v;
  drop_missing(imu.t_s, imu_depth(imu), ref_t, ref_v);
  for (const DiveSample& s : dive.samples) {
    all_t.push_back(s.t_s);
    all_v.push_back(s.depth_m);
  }
  drop_missing(all_t, all_v, dc_t, dc_v);
  if (ref_t.size() < 2 || dc_t.size() < 2) {
    throw InputError(file.source, 0, 0,
                     "cannot align its clock: " +
                         std::string(ref_t.size() < 2 ? "the IMU log has no depth or pressure"
                                                      : "it has no depth profile") +
                         "; give the offset (--offset " +
                         std::filesystem::path(file.source).filename().string() + "=SECONDS)");
  }
  const double span = (ref_t.back() - ref_t.front()) + (dc_t.back() - dc_t.front());
  const double max_lag = clocks_known ? settings.max_lag_s : span;
  const DepthCorrelation best =
      correlate_depths(ref_t, ref_v, dc_t, dc_v, nominal_s, max_lag, settings);
  if (!(best.correlation >= settings.min_correlation)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "its depth curve does not match the IMU log's (best correlation %.2f at a clock "
                  "offset of %.0f s, "
                  "need %.2f): is it the same dive? Give --offset SOURCE=SECONDS to force it",
                  best.correlation, best.lag_s - nominal_s, settings.min_correlation);
    throw InputError(file.source, 0, 0, text);
  }
  alignment.clock_offset_s = best.lag_s - nominal_s;
  alignment.correlation = best.correlation;
  return alignment;
}

void add_computer_data(SensorLog& log, const DiveRecord& dive, double shift_s,
                       const std::string& source) {
  std::vector<double> t, depth, temp;
  for (const DiveSample& s : dive.samples) {
    if (!t.empty() && s.t_s <= t.back()) continue;
    t.push_back(s.t_s + shift_s);
    depth.push_back(s.depth_m);
    temp.push_back(s.temp_c);
  }
  log.depth_m.assign(log.size(), kNaN);
  const bool has_temp =
      std::any_of(temp.begin(), temp.end(), [](double v) { return !std::isnan(v); });
  if (has_temp && !log.has_temperature()) log.temp_c.assign(log.size(), kNaN);
  for (std::size_t i = 0; i < log.size(); ++i) {
    log.depth_m[i] = interpolate_at(t, depth, log.t_s[i]);
    if (has_temp && std::isnan(log.temp_c[i])) log.temp_c[i] = interpolate_at(t, temp, log.t_s[i]);
  }
  for (const DiveFix& fix : dive.fixes) {
    if (std::isnan(fix.t_s)) continue;  // a site's catalogue position has no time
    log.fixes.push_back({fix.t_s + shift_s, fix.lat_deg, fix.lon_deg, kComputerFixSigmaM});
  }
  std::sort(log.fixes.begin(), log.fixes.end(),
            [](const SurfaceFix& a, const SurfaceFix& b) { return a.t_s < b.t_s; });
  log.metadata["depth_source"] = source;
}

}  // namespace

DepthCorrelation correlate_depths(const std::vector<double>& reference_t_s,
                                  const std::vector<double>& reference_depth_m,
                                  const std::vector<double>& other_t_s,
                                  const std::vector<double>& other_depth_m, double nominal_lag_s,
                                  double max_lag_s, const MergeSettings& settings) {
  std::vector<double> grid, reference;
  for (double g = reference_t_s.front(); g <= reference_t_s.back(); g += settings.grid_s) {
    grid.push_back(g);
    reference.push_back(interpolate_at(reference_t_s, reference_depth_m, g));
  }
  const double other_span = other_t_s.back() - other_t_s.front();
  const double min_overlap = std::max(kMinOverlapS, settings.min_overlap_fraction * other_span);
  const auto r_at = [&](double lag) {
    return correlation_at(grid, reference, other_t_s, other_depth_m, lag, min_overlap,
                          settings.grid_s);
  };
  DepthCorrelation best;
  const long steps = static_cast<long>(std::ceil(max_lag_s / settings.grid_s));
  for (long k = -steps; k <= steps; ++k) {
    const double lag = nominal_lag_s + k * settings.grid_s;
    const double r = r_at(lag);
    if (r > best.correlation) best = {lag, r};
  }
  // A parabola through the peak and its neighbours gives the sub-grid lag.
  const double before = r_at(best.lag_s - settings.grid_s);
  const double after = r_at(best.lag_s + settings.grid_s);
  const double curvature = before - 2.0 * best.correlation + after;
  if (before > -1.0 && after > -1.0 && curvature < 0.0) {
    best.lag_s += 0.5 * settings.grid_s * (before - after) / curvature;
  }
  return best;
}

MergedLog merge_sources(SensorLog imu, std::optional<double> imu_start_utc_s,
                        const std::vector<std::pair<DiveFile, std::size_t>>& computers,
                        const MergeSettings& settings) {
  MergedLog merged;
  merged.sources.push_back({imu.source, 0.0, std::nullopt, false});
  for (const auto& [file, dive_number] : computers) {
    const DiveRecord& dive = pick_dive(file, dive_number);
    double nominal_s = 0.0;
    const SourceAlignment alignment = align(imu, imu_start_utc_s, file, dive, settings, nominal_s);
    add_computer_data(imu, dive, nominal_s + alignment.clock_offset_s, file.source);
    merged.sources.push_back(alignment);
  }
  merged.log = std::move(imu);
  return merged;
}

}  // namespace divenav
