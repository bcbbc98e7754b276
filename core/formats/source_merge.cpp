#include "formats/source_merge.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "formats/route_track.hpp"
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

// `imu_depth_m`: the log's depth per row (imu_depth), computed once for every computer.
SourceAlignment align(const SensorLog& imu, const std::vector<double>& imu_depth_m,
                      std::optional<double> imu_start, const DiveFile& file, const DiveRecord& dive,
                      const MergeSettings& settings, double& nominal_s) {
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
  drop_missing(imu.t_s, imu_depth_m, ref_t, ref_v);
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

struct Profile {
  std::vector<double> t_s;
  std::vector<double> depth_m;
  std::vector<double> temp_c;
};

Profile computer_profile(const DiveRecord& dive, double shift_s) {
  Profile p;
  for (const DiveSample& s : dive.samples) {
    if (!p.t_s.empty() && s.t_s + shift_s <= p.t_s.back()) continue;
    p.t_s.push_back(s.t_s + shift_s);
    p.depth_m.push_back(s.depth_m);
    p.temp_c.push_back(s.temp_c);
  }
  return p;
}

// The computer's temperature where the log has none, and its timed fixes.
void add_computer_fixes_and_temperature(SensorLog& log, const DiveRecord& dive, const Profile& p,
                                        double shift_s) {
  const bool has_temp =
      std::any_of(p.temp_c.begin(), p.temp_c.end(), [](double v) { return !std::isnan(v); });
  if (has_temp && !log.has_temperature()) log.temp_c.assign(log.size(), kNaN);
  for (std::size_t i = 0; has_temp && i < log.size(); ++i) {
    if (std::isnan(log.temp_c[i])) log.temp_c[i] = interpolate_at(p.t_s, p.temp_c, log.t_s[i]);
  }
  for (const DiveFix& fix : dive.fixes) {
    if (std::isnan(fix.t_s)) continue;  // a site's catalogue position has no time
    log.fixes.push_back({fix.t_s + shift_s, fix.lat_deg, fix.lon_deg, kComputerFixSigmaM});
  }
  std::sort(log.fixes.begin(), log.fixes.end(),
            [](const SurfaceFix& a, const SurfaceFix& b) { return a.t_s < b.t_s; });
}

void take_depth(SensorLog& log, const Profile& p) {
  log.depth_m.assign(log.size(), kNaN);
  for (std::size_t i = 0; i < log.size(); ++i)
    log.depth_m[i] = interpolate_at(p.t_s, p.depth_m, log.t_s[i]);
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

double depth_sigma_1hz_m(const std::vector<double>& t_s, const std::vector<double>& depth_m) {
  std::vector<double> t;
  std::vector<double> z;
  drop_missing(t_s, depth_m, t, z);
  if (z.size() < 3 || t.back() <= t.front()) return std::numeric_limits<double>::infinity();
  double step_m = std::numeric_limits<double>::infinity();
  std::vector<double> second_difference(z.size() - 2);
  for (std::size_t i = 1; i < z.size(); ++i) {
    const double d = std::abs(z[i] - z[i - 1]);
    if (d > 1e-9) step_m = std::min(step_m, d);
    if (i + 1 < z.size()) second_difference[i - 1] = std::abs(z[i + 1] - 2.0 * z[i] + z[i - 1]);
  }
  if (!std::isfinite(step_m)) step_m = 0.0;  // a constant series: no step seen
  const auto middle = second_difference.begin() + second_difference.size() / 2;
  std::nth_element(second_difference.begin(), middle, second_difference.end());
  const double scatter_m = 1.4826 * *middle / std::sqrt(6.0);  // MAD → σ, then / √6
  const double per_second = static_cast<double>(z.size() - 1) / (t.back() - t.front());
  return std::sqrt(step_m * step_m / 12.0 + scatter_m * scatter_m / std::max(1.0, per_second));
}

MergedLog merge_sources(SensorLog imu, std::optional<double> imu_start_utc_s,
                        const std::vector<std::pair<DiveFile, std::size_t>>& computers,
                        const MergeSettings& settings) {
  MergedLog merged;
  const bool imu_has_depth = imu.has_depth() || imu.has_pressure();
  const std::vector<double> imu_depth_m = imu_depth(imu);
  const double imu_sigma_m = imu_has_depth ? depth_sigma_1hz_m(imu.t_s, imu_depth_m)
                                           : std::numeric_limits<double>::infinity();
  merged.sources.push_back({imu.source, 0.0, std::nullopt, false, imu_sigma_m});
  double best_sigma_m = imu_sigma_m;
  std::optional<Profile> best_profile;
  merged.depth_source = imu_has_depth ? imu.source : "";
  for (const auto& [file, dive_number] : computers) {
    const DiveRecord& dive = pick_dive(file, dive_number);
    double nominal_s = 0.0;
    SourceAlignment alignment =
        align(imu, imu_depth_m, imu_start_utc_s, file, dive, settings, nominal_s);
    const double shift_s = nominal_s + alignment.clock_offset_s;
    Profile profile = computer_profile(dive, shift_s);
    add_computer_fixes_and_temperature(imu, dive, profile, shift_s);
    alignment.depth_sigma_m = depth_sigma_1hz_m(profile.t_s, profile.depth_m);
    if (!dive.route.empty()) {
      DeviceRoute route{file.source, route_track(dive)};
      for (double& t : route.track.t_s) t += shift_s;
      merged.device_routes.push_back(std::move(route));
    }
    // Ties go to the later source: a dive computer made for depth after the IMU log.
    if (alignment.depth_sigma_m <= best_sigma_m) {
      best_sigma_m = alignment.depth_sigma_m;
      best_profile = std::move(profile);
      merged.depth_source = file.source;
    }
    merged.sources.push_back(alignment);
  }
  if (best_profile) take_depth(imu, *best_profile);
  if (!merged.depth_source.empty()) imu.metadata["depth_source"] = merged.depth_source;
  merged.log = std::move(imu);
  return merged;
}

}  // namespace divenav
