#pragma once
// One dive from several sources (docs/formats.md, "Several sources"): the IMU log and a dive
// computer's file disagree on the clock. The offset is found by cross-correlating the depth
// curves — the phone's pressure depth (or its depth column) against the computer's depth — on
// a 1 s grid, refined by a parabola through the peak; `--offset SOURCE=SECONDS` overrides it,
// and curves that do not match (wrong dive) are refused. The merged log takes the depth from the
// source that resolves it best (`depth_sigma_1hz_m`), the temperature from the computer when the
// log has none, and the timed fixes of every source.
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "formats/dive_file.hpp"
#include "io/sensor_log.hpp"
#include "track/track.hpp"

namespace divenav {

struct MergeSettings {
  double grid_s = 1.0;
  double max_lag_s = 900.0;           // search ± this around the clocks' nominal alignment
  double min_correlation = 0.8;       // below: the curves are not the same dive
  double min_overlap_fraction = 0.5;  // of the computer's profile, at the chosen lag
  std::map<std::string, double> given_offsets_s;  // by source (path as given or file name)
};

// clock_offset_s: add it to the source's own clock (its start time + t) to get the IMU log's.
struct SourceAlignment {
  std::string source;
  double clock_offset_s = 0.0;
  std::optional<double> correlation;  // of the depth curves at that offset; none when given
  bool given = false;
  double depth_sigma_m = std::numeric_limits<double>::quiet_NaN();  // depth_sigma_1hz_m
};

// How well a depth series resolves a dive, as a 1σ at 1 Hz (m): its quantisation step q
// (q²/12) and its sample-to-sample scatter (robust, from second differences: white noise σ gives
// 6σ²; at a coarse rate they measure the motion linear interpolation misses), averaged over the
// samples one second holds. NaN samples are skipped; infinity with fewer than 3 samples.
[[nodiscard]] double depth_sigma_1hz_m(const std::vector<double>& t_s,
                                       const std::vector<double>& depth_m);

struct DepthCorrelation {
  double lag_s = 0.0;
  double correlation = -1.0;
};

// Lag (s) that best aligns `other` onto `reference`: other's depth at time t is reference's at
// t + lag. Both are (t, depth) series; `lags_s` is searched from -max to +max around `nominal`.
[[nodiscard]] DepthCorrelation correlate_depths(const std::vector<double>& reference_t_s,
                                                const std::vector<double>& reference_depth_m,
                                                const std::vector<double>& other_t_s,
                                                const std::vector<double>& other_depth_m,
                                                double nominal_lag_s, double max_lag_s,
                                                const MergeSettings& settings);

// A source's own route (a Suunto DiveRoute, a scooter console) on the IMU log's clock, corrected
// by its fixes (formats/route_track.hpp), to be shown beside DiveNav's reconstruction.
struct DeviceRoute {
  std::string source;
  Track track;
};

struct MergedLog {
  SensorLog log;
  std::vector<DeviceRoute> device_routes;
  std::vector<SourceAlignment> sources;  // the IMU log first (offset 0)
  std::string depth_source;              // the source whose depth the log now carries
};

// `imu_start_utc_s`: the IMU log's clock at t = 0, when known. Throws InputError naming the
// computer file when its depth curve does not match the log's.
[[nodiscard]] MergedLog merge_sources(
    SensorLog imu, std::optional<double> imu_start_utc_s,
    const std::vector<std::pair<DiveFile, std::size_t>>& computers,
    const MergeSettings& settings = {});

}  // namespace divenav
