#include "modes/mode_frame_features.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "signal/moving_window.hpp"

namespace divenav {
namespace {

// Maximum of x over [i - back, i + ahead] (clipped at the ends), in O(n) with a monotone deque.
std::vector<double> window_max(const std::vector<double>& x, std::size_t back, std::size_t ahead) {
  const std::size_t n = x.size();
  std::vector<double> out(n);
  std::deque<std::size_t> maxima;  // indices in the window, values decreasing
  std::size_t next = 0;            // first index not yet pushed
  for (std::size_t i = 0; i < n; ++i) {
    for (const std::size_t hi = std::min(n, i + ahead + 1); next < hi; ++next) {
      while (!maxima.empty() && x[maxima.back()] <= x[next]) maxima.pop_back();
      maxima.push_back(next);
    }
    const std::size_t lo = i >= back ? i - back : 0;
    while (maxima.front() < lo) maxima.pop_front();
    out[i] = x[maxima.front()];
  }
  return out;
}

std::size_t frames(double seconds, double rate_hz) {
  return static_cast<std::size_t>(std::lround(seconds * rate_hz));
}

// A signal, its 1 s and 4 s centred means, and the maxima of the last and next 3 s and 8 s.
void add_context(const std::vector<double>& x, double rate_hz,
                 std::vector<std::vector<double>>& columns) {
  columns.push_back(x);
  columns.push_back(moving_mean(x, frames(0.5, rate_hz)));
  columns.push_back(moving_mean(x, frames(2.0, rate_hz)));
  for (const double span_s : {3.0, 8.0}) {
    columns.push_back(window_max(x, frames(span_s, rate_hz), 0));
    columns.push_back(window_max(x, 0, frames(span_s, rate_hz)));
  }
}

std::vector<std::string> context_names(const std::string& signal) {
  return {signal,
          signal + "_mean1s",
          signal + "_mean4s",
          signal + "_pastmax3s",
          signal + "_nextmax3s",
          signal + "_pastmax8s",
          signal + "_nextmax8s"};
}

// The glide's deceleration: forward acceleration averaged over 1, 2 and 4 s, centred, and over
// the 4 s before and after the frame.
void add_forward(const std::vector<double>& forward, double rate_hz,
                 std::vector<std::vector<double>>& columns) {
  for (const double span_s : {1.0, 2.0, 4.0}) {
    columns.push_back(moving_mean(forward, frames(0.5 * span_s, rate_hz)));
  }
  const std::vector<double> mean4 = columns.back();
  const std::size_t shift = frames(2.0, rate_hz);
  std::vector<double> before(forward.size()), after(forward.size());
  for (std::size_t i = 0; i < forward.size(); ++i) {
    before[i] = mean4[i >= shift ? i - shift : 0];
    after[i] = mean4[std::min(forward.size() - 1, i + shift)];
  }
  columns.push_back(before);
  columns.push_back(after);
}

// x over its dive-wide 90th percentile (settled frames): a diver's activity relative to their own
// kicking, which most of a dive is; a slow kicker's smaller accelerations then look alike.
std::vector<double> relative_to_dive(const std::vector<double>& x, const ModeFeatures& f) {
  std::vector<double> settled;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!f.transient[i]) settled.push_back(x[i]);
  }
  if (settled.empty()) return std::vector<double>(x.size(), 0.0);
  const auto at = settled.begin() + static_cast<std::ptrdiff_t>(0.9 * (settled.size() - 1));
  std::nth_element(settled.begin(), at, settled.end());
  const double level = std::max(*at, 1e-6);
  std::vector<double> out(x.size());
  std::transform(x.begin(), x.end(), out.begin(), [level](double v) { return v / level; });
  return out;
}

std::vector<double> absolute(const std::vector<double>& x) {
  std::vector<double> out(x.size());
  std::transform(x.begin(), x.end(), out.begin(), [](double v) { return std::abs(v); });
  return out;
}

}  // namespace

const std::vector<std::string>& mode_frame_feature_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const char* signal : {"accel_activity", "gyro_activity"}) {
      for (const std::string& name : context_names(signal)) out.push_back(name);
    }
    for (const char* name :
         {"forward_mean1s", "forward_mean2s", "forward_mean4s", "forward_before4s",
          "forward_after4s", "vibration", "tilt_spread", "tilt_spread_nextmax8s", "turn_rate",
          "band_magnitude_abs", "accel_activity_mean4s_rel", "gyro_activity_mean4s_rel"}) {
      out.emplace_back(name);
    }
    return out;
  }();
  return names;
}

std::vector<float> mode_frame_features(const ModeFeatures& f) {
  std::vector<std::vector<double>> columns;
  add_context(f.accel_activity_mps2, f.rate_hz, columns);
  add_context(f.gyro_activity_radps, f.rate_hz, columns);
  add_forward(f.forward_accel_mps2, f.rate_hz, columns);
  columns.push_back(f.vibration_mps2);
  columns.push_back(f.tilt_spread_deg);
  columns.push_back(window_max(f.tilt_spread_deg, 0, frames(8.0, f.rate_hz)));
  columns.push_back(f.turn_rate_radps);
  columns.push_back(moving_mean(absolute(f.band_magnitude_mps2), frames(1.0, f.rate_hz)));
  columns.push_back(relative_to_dive(columns[2], f));  // accel activity, 4 s mean
  columns.push_back(relative_to_dive(columns[9], f));  // gyro activity, 4 s mean
  const std::size_t width = columns.size();
  std::vector<float> out(f.size() * width);
  for (std::size_t c = 0; c < width; ++c) {
    for (std::size_t i = 0; i < f.size(); ++i) {
      out[i * width + c] = static_cast<float>(columns[c][i]);
    }
  }
  return out;
}

}  // namespace divenav
