#pragma once
// Looking samples up by time and thinning long series for drawing. A 2-hour, 100 Hz dive has
// 720,000 samples; a chart 1000 pixels wide needs about 2 per pixel column (its minimum and
// maximum), so every peak stays visible while the chart stays fast.
#include <cstddef>
#include <vector>

namespace divenav::ui {

// Index of the sample nearest to `time_s` in the ascending `t_s` (0 for an empty series).
[[nodiscard]] std::size_t nearest_index(const std::vector<double>& t_s, double time_s);

// Linear interpolation of `values` at `time_s` (clamped to the ends; NaN when empty).
[[nodiscard]] double value_at(const std::vector<double>& t_s, const std::vector<double>& values,
                              double time_s);

struct SampledSeries {
  std::vector<double> t_s;
  std::vector<double> value;
};

// Samples of [from_s, to_s] thinned to at most 2 per bucket (the bucket's minimum and maximum,
// in time order), `buckets` buckets across the span. NaN values (a sensor that did not sample in
// that row) are skipped.
[[nodiscard]] SampledSeries min_max_decimate(const std::vector<double>& t_s,
                                             const std::vector<double>& values, double from_s,
                                             double to_s, std::size_t buckets);

// A band (e.g. ±σ) thinned to one point per bucket: the bucket's lowest `low` and highest `high`,
// at the bucket's mean time, so the thinned band always covers the full one.
struct SampledBand {
  std::vector<double> t_s;
  std::vector<double> low;
  std::vector<double> high;
};
[[nodiscard]] SampledBand envelope_decimate(const std::vector<double>& t_s,
                                            const std::vector<double>& low,
                                            const std::vector<double>& high, double from_s,
                                            double to_s, std::size_t buckets);

// The band centre ± sigma (centre null: around zero) thinned like envelope_decimate, without
// building the band's edges first.
[[nodiscard]] SampledBand band_decimate(const std::vector<double>& t_s,
                                        const std::vector<double>* centre,
                                        const std::vector<double>& sigma, double from_s,
                                        double to_s, std::size_t buckets);

// Angles (deg) made continuous: each step is taken the short way round, so a heading passing
// north reads 359 → 361 instead of 359 → 1.
[[nodiscard]] std::vector<double> unwrap_degrees(const std::vector<double>& angles_deg);
// An angle difference folded into (-180, 180].
[[nodiscard]] double wrap_180(double angle_deg);

}  // namespace divenav::ui
