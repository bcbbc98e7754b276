#include "modes/mode_detector.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "modes/learned_mode_classifier.hpp"
#include "signal/moving_window.hpp"

namespace divenav {
namespace {

struct Run {
  std::size_t first = 0;
  std::size_t end = 0;  // one past the last frame
  MotionMode mode = MotionMode::unknown;
};

std::vector<Run> runs_of(const std::vector<MotionMode>& labels) {
  std::vector<Run> runs;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (runs.empty() || runs.back().mode != labels[i]) runs.push_back({i, i, labels[i]});
    runs.back().end = i + 1;
  }
  return runs;
}

// Unknown where the device is re-oriented, kick with hysteresis on the activity, rest elsewhere.
std::vector<MotionMode> first_labels(const ModeFeatures& f, const ModeSettings& s) {
  std::vector<MotionMode> labels(f.size(), MotionMode::rest);
  bool kicking = false;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double activity = f.accel_activity_mps2[i];
    kicking = kicking ? activity > s.kick_off_mps2 : activity > s.kick_on_mps2;
    kicking = kicking && f.gyro_activity_radps[i] > s.kick_gyro_on_radps;
    if (f.tilt_spread_deg[i] > s.unknown_tilt_deg) {
      labels[i] = MotionMode::unknown;
    } else if (kicking) {
      labels[i] = MotionMode::kick;
    }
  }
  return labels;
}

// The zero-phase band-pass spreads a kick run's edges over its impulse response (±3 s): a step
// in the kick envelope is blurred symmetrically, so the true edge is where the activity crosses
// half the run's level. Runs are shrunk to those crossings.
void refine_kick_edges(const ModeFeatures& f, const ModeSettings& s,
                       std::vector<MotionMode>& labels) {
  const auto local = static_cast<std::size_t>(s.kick_edge_window_s * f.rate_hz);
  // Median activity of frames [first, end).
  const auto level = [&](std::size_t first, std::size_t end) {
    std::vector<double> a(f.accel_activity_mps2.begin() + static_cast<std::ptrdiff_t>(first),
                          f.accel_activity_mps2.begin() + static_cast<std::ptrdiff_t>(end));
    std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(a.size() / 2), a.end());
    return a[a.size() / 2];
  };
  for (const Run& run : runs_of(labels)) {
    if (run.mode != MotionMode::kick) continue;
    // The level next to each edge: a run may slow down (a 0.5 Hz ascent after a fast leg).
    const std::size_t span = std::min(local, run.end - run.first);
    const double start_edge = s.kick_edge_fraction * level(run.first, run.first + span);
    const double end_edge = s.kick_edge_fraction * level(run.end - span, run.end);
    std::size_t first = run.first;
    while (first < run.end && f.accel_activity_mps2[first] < start_edge) {
      labels[first++] = MotionMode::rest;
    }
    std::size_t last = run.end;
    while (last > first && f.accel_activity_mps2[last - 1] < end_edge) {
      labels[--last] = MotionMode::rest;
    }
  }
}

// A swimmer's kicks come in bursts with short glides between them (the frog-kick technique):
// inside a kick run, frames whose activity falls below `kick_pause_fraction` of the local kicking
// level (the 80th percentile over `kick_edge_window_s`, centred, so the level holds whatever the
// share of pauses) are pauses, not kicks. The zero-phase band-pass blurs an edge symmetrically,
// so a pause's edges sit where the activity crosses about half the level.
void split_kick_runs_at_pauses(const ModeFeatures& f, const ModeSettings& s,
                               std::vector<MotionMode>& labels) {
  const std::vector<double>& activity = f.accel_activity_mps2;
  const auto half = static_cast<std::size_t>(0.5 * s.kick_edge_window_s * f.rate_hz);
  std::vector<double> window;
  std::deque<std::size_t> maxima;  // the window's frames in order, activity decreasing
  for (const Run& run : runs_of(labels)) {
    if (run.mode != MotionMode::kick) continue;
    maxima.clear();
    std::size_t next = run.first;  // the first frame not yet in the window
    for (std::size_t i = run.first; i < run.end; ++i) {
      const std::size_t lo = i >= run.first + half ? i - half : run.first;
      const std::size_t hi = std::min(run.end, i + half + 1);
      for (; next < hi; ++next) {
        while (!maxima.empty() && activity[maxima.back()] <= activity[next]) maxima.pop_back();
        maxima.push_back(next);
      }
      while (maxima.front() < lo) maxima.pop_front();
      // The 80th percentile is at most the window's maximum: most kicking frames need no sort.
      if (activity[i] >= s.kick_pause_fraction * activity[maxima.front()]) continue;
      window.assign(activity.begin() + static_cast<std::ptrdiff_t>(lo),
                    activity.begin() + static_cast<std::ptrdiff_t>(hi));
      const auto at = window.begin() + static_cast<std::ptrdiff_t>(0.8 * (window.size() - 1));
      std::nth_element(window.begin(), at, window.end());
      if (activity[i] < s.kick_pause_fraction * *at) labels[i] = MotionMode::rest;
    }
  }
}

// A fin kick's body oscillation builds up and dies down over about half a second after the diver
// starts or stops kicking (the legs' and fins' inertia; the simulator's envelope time constant is
// 0.6 s), so both edges of a kick run found on the oscillation are late by about as much: the
// runs are moved earlier by `kick_lead_s`.
void lead_kick_runs(const ModeFeatures& f, const ModeSettings& s, std::vector<MotionMode>& labels) {
  const auto lead = static_cast<std::size_t>(std::lround(s.kick_lead_s * f.rate_hz));
  if (lead == 0) return;
  for (const Run& run : runs_of(labels)) {
    if (run.mode != MotionMode::kick) continue;
    const std::size_t first = run.first >= lead ? run.first - lead : 0;
    for (std::size_t i = first; i < run.first; ++i) {
      if (labels[i] == MotionMode::rest) labels[i] = MotionMode::kick;
    }
    const std::size_t end = std::max(run.first, run.end >= lead ? run.end - lead : 0);
    const bool last_frame = run.end == labels.size();
    if (!last_frame)
      std::fill(labels.begin() + static_cast<std::ptrdiff_t>(end),
                labels.begin() + static_cast<std::ptrdiff_t>(run.end), MotionMode::rest);
  }
}

// A diver coasts after kicking, slowed by drag (time constant ~4 s); one who stops brakes
// within about a second. A few seconds into the quiet stretch the forward deceleration tells
// them apart: still above `glide_decel_mps2` while coasting, near zero once stopped. A short
// pause between kicks (shorter than the probe) is a coast. A glide lasts until the deceleration
// has settled for `glide_settle_s`, at most `max_glide_s`.
void diver_glides(const ModeFeatures& f, const ModeSettings& s, std::vector<MotionMode>& labels) {
  const auto half = static_cast<std::size_t>(f.rate_hz);  // 2 s moving mean
  const std::vector<double> forward = moving_mean(f.forward_accel_mps2, half);
  const auto frames = [&](double seconds) { return static_cast<std::size_t>(seconds * f.rate_hz); };
  const std::vector<Run> runs = runs_of(labels);
  for (std::size_t r = 1; r < runs.size(); ++r) {
    const Run& run = runs[r];
    if (run.mode != MotionMode::rest || runs[r - 1].mode != MotionMode::kick) continue;
    // Only after kicking that will stay kicking: a flicker shorter than `min_kick_s` (the 36 s
    // band rings for about 2 s around the surface figure-eight) is merged away later and leaves
    // no coast behind.
    if (runs[r - 1].end - runs[r - 1].first < frames(s.min_kick_s)) continue;
    const std::size_t probe_first = run.first + frames(s.glide_probe_s - 1.0);
    const std::size_t probe_end = run.first + frames(s.glide_probe_s + 1.0);
    std::size_t glide_end = run.end;  // short pauses: a coast throughout
    if (probe_end <= run.end) {
      double decel = 0.0;
      for (std::size_t i = probe_first; i < probe_end; ++i) decel -= forward[i];
      decel /= static_cast<double>(probe_end - probe_first);
      if (decel < s.glide_decel_mps2) continue;
      // The shape of the slowing: a coast's deceleration decays with the drag's time constant
      // (τ ≥ 2 s), a stop's within a second, so at the probe a coast keeps e^(-(probe - 1) / τ)
      // of its first two seconds' deceleration (0.18 for τ = 2 s, 0.03 for τ = 1 s). This
      // separates them where the phone's few-hundredths of a m/s² of bias in the forward
      // acceleration (its gravity estimate) reach the probe's threshold.
      if (s.glide_shape_ratio > 0.0) {
        double early = 0.0;
        for (std::size_t i = run.first; i < run.first + frames(2.0); ++i) early -= forward[i];
        if (decel < s.glide_shape_ratio * early / static_cast<double>(frames(2.0))) continue;
      }
      const std::size_t limit = std::min(run.end, run.first + frames(s.max_glide_s));
      std::size_t calm = 0;
      glide_end = limit;
      for (std::size_t i = probe_end; i < limit; ++i) {
        calm = -forward[i] < s.glide_end_decel_mps2 ? calm + 1 : 0;
        if (calm >= frames(s.glide_settle_s)) {
          glide_end = i + 1 - calm;
          break;
        }
      }
    }
    std::fill(labels.begin() + static_cast<std::ptrdiff_t>(run.first),
              labels.begin() + static_cast<std::ptrdiff_t>(glide_end), MotionMode::glide);
  }
}

// A pushed board: pushes accelerate it forward, rolling vibrates it, turning on the spot is
// neither (unknown); a still board is at rest.
std::vector<MotionMode> vehicle_labels(const ModeFeatures& f, const ModeSettings& s) {
  const std::vector<double> forward =
      moving_mean(f.forward_accel_mps2, static_cast<std::size_t>(0.25 * f.rate_hz));
  std::vector<MotionMode> labels(f.size(), MotionMode::rest);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.turn_rate_radps[i] > s.turn_on_radps || f.tilt_spread_deg[i] > s.unknown_tilt_deg) {
      labels[i] = MotionMode::unknown;
    } else if (forward[i] > s.push_on_mps2) {
      labels[i] = MotionMode::kick;
    } else if (f.vibration_mps2[i] > s.vibration_on_mps2) {
      labels[i] = MotionMode::glide;
    }
  }
  return labels;
}

// One push is one kick cycle: from its start to the next push's start.
std::vector<KickCycle> push_cycles(const ModeFeatures& f, const std::vector<MotionMode>& labels) {
  const std::vector<double> forward =
      moving_mean(f.forward_accel_mps2, static_cast<std::size_t>(0.25 * f.rate_hz));
  std::vector<KickCycle> cycles;
  for (const Run& run : runs_of(labels)) {
    if (run.mode != MotionMode::kick) continue;
    KickCycle cycle;
    cycle.t_s = f.t_s[run.first];
    cycle.amplitude_mps2 =
        *std::max_element(forward.begin() + static_cast<std::ptrdiff_t>(run.first),
                          forward.begin() + static_cast<std::ptrdiff_t>(run.end));
    if (!cycles.empty()) {
      cycles.back().period_s = cycle.t_s - cycles.back().t_s;
      cycles.back().cadence_hz = 1.0 / cycles.back().period_s;
    }
    cycles.push_back(cycle);
  }
  return cycles;
}

double minimum_s(MotionMode mode, const ModeSettings& s) {
  switch (mode) {
    case MotionMode::kick:
      return s.min_kick_s;
    case MotionMode::rest:
      return s.min_rest_s;
    case MotionMode::glide:
      return s.min_glide_s;
    case MotionMode::unknown:
      return s.min_unknown_s;
  }
  return 0.0;
}

// Runs shorter than their minimum take the mode of their longer neighbour, shortest first,
// until none is left (a flicker of kick inside a rest disappears; two rests joined by it merge).
void enforce_minimum_durations(const ModeFeatures& f, const ModeSettings& s,
                               std::vector<MotionMode>& labels) {
  for (std::size_t pass = 0; pass < labels.size(); ++pass) {
    const std::vector<Run> runs = runs_of(labels);
    if (runs.size() < 2) return;
    std::size_t worst = runs.size();
    double worst_s = 0.0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const double length_s = static_cast<double>(runs[r].end - runs[r].first) / f.rate_hz;
      if (length_s < minimum_s(runs[r].mode, s) && (worst == runs.size() || length_s < worst_s)) {
        worst = r;
        worst_s = length_s;
      }
    }
    if (worst == runs.size()) return;
    const auto length = [&](std::size_t r) { return runs[r].end - runs[r].first; };
    std::size_t into = worst == 0 ? 1 : worst - 1;
    if (worst > 0 && worst + 1 < runs.size() && length(worst + 1) > length(worst - 1)) {
      into = worst + 1;
    }
    std::fill(labels.begin() + static_cast<std::ptrdiff_t>(runs[worst].first),
              labels.begin() + static_cast<std::ptrdiff_t>(runs[worst].end), runs[into].mode);
  }
}

// Frames at the ends whose band-pass depends on padding take the nearest settled frame's mode.
void hold_over_transients(const ModeFeatures& f, std::vector<MotionMode>& labels) {
  std::size_t first = 0;
  while (first < f.size() && f.transient[first]) ++first;
  if (first == f.size()) return;
  std::size_t last = f.size() - 1;
  while (last > first && f.transient[last]) --last;
  std::fill(labels.begin(), labels.begin() + static_cast<std::ptrdiff_t>(first), labels[first]);
  std::fill(labels.begin() + static_cast<std::ptrdiff_t>(last) + 1, labels.end(), labels[last]);
}

std::vector<MotionMode> frames_to_rows(const ModeFeatures& f,
                                       const std::vector<MotionMode>& frame_modes,
                                       std::size_t row_count) {
  std::vector<MotionMode> per_sample(f.imu.size(), MotionMode::unknown);
  for (std::size_t k = 0; k < f.size(); ++k) {
    const std::size_t end = k + 1 < f.size() ? f.first_imu[k + 1] : f.imu.size();
    std::fill(per_sample.begin() + static_cast<std::ptrdiff_t>(f.first_imu[k]),
              per_sample.begin() + static_cast<std::ptrdiff_t>(end), frame_modes[k]);
  }
  return spread_to_rows(f.imu, per_sample, row_count, MotionMode::unknown);
}

}  // namespace

ModeSettings mode_settings_for(Platform platform) {
  ModeSettings settings;
  settings.platform = platform;
  if (platform == Platform::foot) {
    // Strides take 0.7-2 s and a walker's turns fill the slow band: the seed's 0.5-4 Hz band.
    settings.features.band_low_hz = 0.5;
    settings.features.filter_span_s = 100.0 / 15.0;
  }
  if (platform == Platform::vehicle) {
    settings.min_kick_s = 0.4;
    settings.min_glide_s = 1.0;
    settings.min_rest_s = 1.0;
    settings.min_unknown_s = 1.0;
  }
  return settings;
}

std::size_t ModeDetection::count(MotionMode mode) const {
  return static_cast<std::size_t>(std::count(mode_per_row.begin(), mode_per_row.end(), mode));
}

ModeDetection detect_motion_modes(const SensorLog& log, const ModeSettings& settings,
                                  const LearnedModeClassifier* learned) {
  ModeDetection out;
  out.features = compute_mode_features(log, settings.features);
  const ModeFeatures& f = out.features;
  if (f.size() == 0) {
    out.mode_per_row.assign(log.size(), MotionMode::unknown);
    return out;
  }
  std::vector<MotionMode> labels;
  if (settings.platform == Platform::vehicle) {
    labels = vehicle_labels(f, settings);  // no band-passed feature: no long transient
    enforce_minimum_durations(f, settings, labels);
    out.kicks = push_cycles(f, labels);
  } else if (learned != nullptr) {
    labels = learned->classify(f);
    hold_over_transients(f, labels);
    enforce_minimum_durations(f, settings, labels);
    out.kicks = detect_kick_cycles(f, labels, settings.cycles);
  } else {
    labels = first_labels(f, settings);
    refine_kick_edges(f, settings, labels);
    if (settings.platform == Platform::diver) split_kick_runs_at_pauses(f, settings, labels);
    hold_over_transients(f, labels);
    if (settings.platform == Platform::diver) {
      lead_kick_runs(f, settings, labels);
      diver_glides(f, settings, labels);
    }
    enforce_minimum_durations(f, settings, labels);
    out.kicks = detect_kick_cycles(f, labels, settings.cycles);
  }
  out.mode_per_row = frames_to_rows(f, labels, log.size());
  out.mode_per_frame = std::move(labels);
  return out;
}

}  // namespace divenav
