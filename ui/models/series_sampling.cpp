#include "models/series_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace divenav::ui {

std::size_t nearest_index(const std::vector<double>& t_s, double time_s) {
  if (t_s.empty()) return 0;
  const auto after = std::lower_bound(t_s.begin(), t_s.end(), time_s);
  if (after == t_s.begin()) return 0;
  if (after == t_s.end()) return t_s.size() - 1;
  const auto before = after - 1;
  return static_cast<std::size_t>((time_s - *before <= *after - time_s ? before : after) -
                                  t_s.begin());
}

double value_at(const std::vector<double>& t_s, const std::vector<double>& values, double time_s) {
  if (t_s.empty() || values.size() != t_s.size()) return std::numeric_limits<double>::quiet_NaN();
  const auto after = std::lower_bound(t_s.begin(), t_s.end(), time_s);
  if (after == t_s.begin()) return values.front();
  if (after == t_s.end()) return values.back();
  const auto high = static_cast<std::size_t>(after - t_s.begin());
  const std::size_t low = high - 1;
  const double span = t_s[high] - t_s[low];
  const double weight = span > 0.0 ? (time_s - t_s[low]) / span : 0.0;
  return values[low] + (values[high] - values[low]) * weight;
}

namespace {

// Appends the extremes of one bucket in time order (one point when they coincide).
void flush_bucket(const std::vector<double>& t_s, const std::vector<double>& values,
                  std::size_t low, std::size_t high, SampledSeries& out) {
  const std::size_t first = std::min(low, high);
  const std::size_t second = std::max(low, high);
  out.t_s.push_back(t_s[first]);
  out.value.push_back(values[first]);
  if (second != first) {
    out.t_s.push_back(t_s[second]);
    out.value.push_back(values[second]);
  }
}

}  // namespace

SampledSeries min_max_decimate(const std::vector<double>& t_s, const std::vector<double>& values,
                               double from_s, double to_s, std::size_t buckets) {
  SampledSeries out;
  if (t_s.size() != values.size() || t_s.empty() || buckets == 0 || !(to_s > from_s)) return out;
  const auto begin =
      static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.end(), from_s) - t_s.begin());
  const auto end =
      static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), to_s) - t_s.begin());
  out.t_s.reserve(2 * buckets + 2);
  out.value.reserve(2 * buckets + 2);
  const double buckets_per_s = static_cast<double>(buckets) / (to_s - from_s);
  long current = -1;
  std::size_t low = 0;
  std::size_t high = 0;
  for (std::size_t i = begin; i < end; ++i) {
    if (std::isnan(values[i])) continue;
    const auto bucket = static_cast<long>((t_s[i] - from_s) * buckets_per_s);
    if (bucket != current) {
      if (current >= 0) flush_bucket(t_s, values, low, high, out);
      current = bucket;
      low = high = i;
      continue;
    }
    if (values[i] < values[low]) low = i;
    if (values[i] > values[high]) high = i;
  }
  if (current >= 0) flush_bucket(t_s, values, low, high, out);
  return out;
}

namespace {

// One point per bucket: the lowest low(i) and highest high(i), at the bucket's mean time.
template <typename Low, typename High>
SampledBand thin_band(const std::vector<double>& t_s, Low low, High high, double from_s,
                      double to_s, std::size_t buckets) {
  SampledBand out;
  const auto begin =
      static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.end(), from_s) - t_s.begin());
  const auto end =
      static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), to_s) - t_s.begin());
  const double buckets_per_s = static_cast<double>(buckets) / (to_s - from_s);
  long current = -1;
  double time_sum = 0.0;
  std::size_t count = 0;
  double lowest = 0.0;
  double highest = 0.0;
  const auto flush = [&] {
    if (count == 0) return;
    out.t_s.push_back(time_sum / static_cast<double>(count));
    out.low.push_back(lowest);
    out.high.push_back(highest);
  };
  for (std::size_t i = begin; i < end; ++i) {
    const double l = low(i);
    const double h = high(i);
    if (std::isnan(l) || std::isnan(h)) continue;
    const auto bucket = static_cast<long>((t_s[i] - from_s) * buckets_per_s);
    if (bucket != current) {
      flush();
      current = bucket;
      time_sum = 0.0;
      count = 0;
      lowest = l;
      highest = h;
    }
    time_sum += t_s[i];
    ++count;
    lowest = std::min(lowest, l);
    highest = std::max(highest, h);
  }
  flush();
  return out;
}

}  // namespace

SampledBand envelope_decimate(const std::vector<double>& t_s, const std::vector<double>& low,
                              const std::vector<double>& high, double from_s, double to_s,
                              std::size_t buckets) {
  if (t_s.size() != low.size() || t_s.size() != high.size() || buckets == 0 || !(to_s > from_s)) {
    return {};
  }
  return thin_band(
      t_s, [&](std::size_t i) { return low[i]; }, [&](std::size_t i) { return high[i]; }, from_s,
      to_s, buckets);
}

SampledBand band_decimate(const std::vector<double>& t_s, const std::vector<double>* centre,
                          const std::vector<double>& sigma, double from_s, double to_s,
                          std::size_t buckets) {
  if (t_s.size() != sigma.size() || (centre && centre->size() != t_s.size()) || buckets == 0 ||
      !(to_s > from_s)) {
    return {};
  }
  const auto middle = [&](std::size_t i) { return centre ? (*centre)[i] : 0.0; };
  return thin_band(
      t_s, [&](std::size_t i) { return middle(i) - sigma[i]; },
      [&](std::size_t i) { return middle(i) + sigma[i]; }, from_s, to_s, buckets);
}

std::vector<double> unwrap_degrees(const std::vector<double>& angles_deg) {
  std::vector<double> out(angles_deg.size(), std::numeric_limits<double>::quiet_NaN());
  double offset = 0.0;
  double previous = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < angles_deg.size(); ++i) {
    const double angle = angles_deg[i];
    if (std::isnan(angle)) continue;
    if (!std::isnan(previous)) offset -= 360.0 * std::round((angle - previous) / 360.0);
    out[i] = angle + offset;
    previous = angle;
  }
  return out;
}

double wrap_180(double angle_deg) {
  double wrapped = std::fmod(angle_deg, 360.0);
  if (wrapped > 180.0) wrapped -= 360.0;
  if (wrapped <= -180.0) wrapped += 360.0;
  return wrapped;
}

}  // namespace divenav::ui
