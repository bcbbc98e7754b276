#pragma once
// One dive from several sources (docs/formats.md, "Several sources"): the IMU log and a dive
// computer's file disagree on the clock. The offset is found by cross-correlating the depth
// curves — the phone's pressure depth (or its depth column) against the computer's depth — on
// a 1 s grid, refined by a parabola through the peak; `--offset SOURCE=SECONDS` overrides it,
// and curves that do not match (wrong dive) are refused. The merged log takes the depth (and
// temperature) from the dive computer, which is made for it, and adds its timed fixes.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "formats/dive_file.hpp"
#include "io/sensor_log.hpp"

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
};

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

struct MergedLog {
  SensorLog log;
  std::vector<SourceAlignment> sources;  // the IMU log first (offset 0)
};

// `imu_start_utc_s`: the IMU log's clock at t = 0, when known. Throws InputError naming the
// computer file when its depth curve does not match the log's.
[[nodiscard]] MergedLog merge_sources(
    SensorLog imu, std::optional<double> imu_start_utc_s,
    const std::vector<std::pair<DiveFile, std::size_t>>& computers,
    const MergeSettings& settings = {});

}  // namespace divenav
