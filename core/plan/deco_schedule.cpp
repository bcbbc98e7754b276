#include "plan/deco_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "plan/plan_error.hpp"

namespace divenav {
namespace {

constexpr double kLast6m_m = 6.0;
constexpr double kTrialStep_s = 2.0;                // Subsurface's base_timestep for trial ascents
constexpr double kAnchorMinBelowSurface_bar = 1.0;  // Subsurface's gf_low_position_min
constexpr double kGiveUp_s = 48.0 * 3600.0;
constexpr double kEpsilon_m = 1e-6;

// The decompressing diver along the profile: tissues, the GF-low anchor, clock, depth, gas.
class Diver {
 public:
  Diver(const DecoSettings& settings, std::vector<ProfileSegment>* segments)
      : s_(settings),
        tissues_(settings.water.surface_pressure_bar),
        anchor_bar_(settings.water.surface_pressure_bar + kAnchorMinBelowSurface_bar),
        segments_(segments) {}

  [[nodiscard]] double clock_s() const { return clock_s_; }
  [[nodiscard]] double depth_m() const { return depth_m_; }
  [[nodiscard]] int gas() const { return gas_; }
  void switch_gas(int gas) { gas_ = gas; }

  [[nodiscard]] double ascent_rate_mps(double depth_m) const {
    return (depth_m > kLast6m_m + kEpsilon_m ? s_.ascent_m_min : s_.ascent_last_6m_m_min) / 60.0;
  }

  // Travel to `target_m` (descent rate down; ascent rates up, slower above 6 m).
  void travel_to(double target_m, SegmentPhase phase) {
    if (target_m > depth_m_) {
      segment(target_m, (target_m - depth_m_) / (s_.descent_m_min / 60.0), phase);
      return;
    }
    if (depth_m_ > kLast6m_m && target_m < kLast6m_m) travel_to(kLast6m_m, phase);
    if (target_m < depth_m_)
      segment(target_m, (depth_m_ - target_m) / ascent_rate_mps(depth_m_), phase);
  }

  void stay(double duration_s, SegmentPhase phase) { segment(depth_m_, duration_s, phase); }

  // The present ceiling under the gradient-factor line (0 at or above the surface).
  [[nodiscard]] double ceiling_m() const { return ceiling_m(tissues_, anchor_bar_); }

  // Can the diver ascend from here to `target_m` now without the ceiling passing the diver?
  [[nodiscard]] bool clear_to_ascend(double target_m) const {
    BuhlmannTissues trial = tissues_;
    double anchor = anchor_bar_;
    double depth = depth_m_;
    while (depth > target_m + kEpsilon_m) {
      const double rate = ascent_rate_mps(depth);
      double next = std::max(target_m, depth - rate * kTrialStep_s);
      if (depth > kLast6m_m + kEpsilon_m) next = std::max(next, std::min(depth, kLast6m_m));
      trial.expose(pressure(depth), pressure(next), (depth - next) / rate, gas_mix());
      anchor = std::max(anchor, trial.ceiling_bar(s_.gf.low));
      if (ceiling_m(trial, anchor) > next + kEpsilon_m) return false;
      depth = next;
    }
    return true;
  }

 private:
  [[nodiscard]] double pressure(double depth_m) const { return s_.water.pressure_bar(depth_m); }
  [[nodiscard]] const BreathingGas& gas_mix() const { return s_.gases[gas_]; }
  [[nodiscard]] double ceiling_m(const BuhlmannTissues& tissues, double anchor_bar) const {
    const double surface = s_.water.surface_pressure_bar;
    return std::max(0.0, s_.water.depth_m(tissues.ceiling_bar(s_.gf, anchor_bar, surface)));
  }

  void segment(double end_m, double duration_s, SegmentPhase phase) {
    if (!(duration_s > 0.0)) {
      depth_m_ = end_m;
      return;
    }
    tissues_.expose(pressure(depth_m_), pressure(end_m), duration_s, gas_mix());
    anchor_bar_ = std::max(anchor_bar_, tissues_.ceiling_bar(s_.gf.low));
    append({clock_s_, clock_s_ + duration_s, depth_m_, end_m, gas_, phase});
    clock_s_ += duration_s;
    depth_m_ = end_m;
  }

  // Consecutive pieces of one stop (or one ascent) become one segment.
  void append(const ProfileSegment& piece) {
    if (!segments_->empty()) {
      ProfileSegment& last = segments_->back();
      const bool level =
          piece.start_depth_m == piece.end_depth_m && last.start_depth_m == last.end_depth_m;
      if (last.phase == piece.phase && last.gas == piece.gas && level &&
          last.end_depth_m == piece.start_depth_m && piece.phase != SegmentPhase::ascent) {
        last.end_s = piece.end_s;
        return;
      }
    }
    segments_->push_back(piece);
  }

  const DecoSettings& s_;
  BuhlmannTissues tissues_;
  double anchor_bar_;
  double clock_s_ = 0.0;
  double depth_m_ = 0.0;
  int gas_ = 0;
  std::vector<ProfileSegment>* segments_;
};

void check_settings(const DecoSettings& s) {
  if (s.gases.empty()) throw PlanValueError("/gases", "a plan needs at least one gas");
  if (!(s.descent_m_min > 0.0 && s.ascent_m_min > 0.0 && s.ascent_last_6m_m_min > 0.0))
    throw PlanValueError("/ascent_m_min", "descent and ascent rates must be > 0");
  if (!(s.stop_step_m > 0.0 && s.deco_step_s > 0.0))
    throw PlanValueError("/stop_step_m", "stop_step_m and deco_step_s must be > 0");
}

// The depths where the ascent may stop, deepest first: the stop grid from the last stop down,
// the gas switch depths, and the surface.
std::vector<double> stop_levels(const DecoSettings& s, double from_m) {
  std::vector<double> levels{0.0};
  for (double d = s.last_stop_m; d < from_m - kEpsilon_m; d += s.stop_step_m) levels.push_back(d);
  for (std::size_t g = 1; g < s.gases.size(); ++g) {
    const double d = switch_depth_m(s.gases[g], s.switch_ppo2_bar, s.water, s.stop_step_m);
    if (d > 0.0 && d < from_m - kEpsilon_m) levels.push_back(d);
  }
  std::sort(levels.begin(), levels.end(), std::greater<>());
  levels.erase(std::unique(levels.begin(), levels.end(),
                           [](double a, double b) { return std::abs(a - b) < kEpsilon_m; }),
               levels.end());
  return levels;
}

// The richest deco gas allowed at `depth_m`, or the current one.
int best_gas(const DecoSettings& s, double depth_m, int current) {
  int best = current;
  for (std::size_t g = 1; g < s.gases.size(); ++g) {
    const double d = switch_depth_m(s.gases[g], s.switch_ppo2_bar, s.water, s.stop_step_m);
    if (d + kEpsilon_m >= depth_m && s.gases[g].o2 > s.gases[best].o2) best = static_cast<int>(g);
  }
  return best;
}

void run_levels(const std::vector<Level>& levels, Diver& diver) {
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const std::string where = "/levels/" + std::to_string(i);
    if (!(levels[i].depth_m > 0.0))
      throw PlanValueError(where + "/depth_m", "a level's depth must be > 0 m");
    diver.travel_to(levels[i].depth_m, levels[i].depth_m > diver.depth_m() ? SegmentPhase::descent
                                                                           : SegmentPhase::ascent);
    const double remaining_s = levels[i].runtime_end_s - diver.clock_s();
    if (remaining_s < -1e-6) {
      throw PlanValueError(where + "/minutes",
                           "level " + std::to_string(i + 1) + " ends at runtime " +
                               std::to_string(levels[i].runtime_end_s / 60.0) +
                               " min but the travel to it already takes until " +
                               std::to_string(diver.clock_s() / 60.0) + " min");
    }
    diver.stay(std::max(0.0, remaining_s), SegmentPhase::level);
  }
}

// Wait at the current stop until the runtime reaches the next multiple of the deco step.
void wait_one_step(const DecoSettings& s, Diver& diver) {
  const double next = (std::floor(diver.clock_s() / s.deco_step_s + 1e-9) + 1.0) * s.deco_step_s;
  diver.stay(next - diver.clock_s(), SegmentPhase::stop);
}

void ascend(const DecoSettings& s, Diver& diver, DecoSchedule& schedule) {
  const std::vector<double> levels = stop_levels(s, diver.depth_m());
  for (std::size_t i = 0; i + 1 < levels.size(); ++i) {
    diver.travel_to(levels[i], SegmentPhase::ascent);
    const double stop_start_s = diver.clock_s();
    const int gas = best_gas(s, diver.depth_m(), diver.gas());
    if (gas != diver.gas()) {
      diver.switch_gas(gas);
      schedule.switches.push_back({diver.depth_m(), diver.clock_s(), gas});
      diver.stay(s.switch_stop_s, SegmentPhase::stop);
    }
    while (!diver.clear_to_ascend(levels[i + 1])) {
      if (diver.clock_s() - stop_start_s > kGiveUp_s)
        throw PlanValueError("/levels", "the decompression does not clear within 48 h");
      wait_one_step(s, diver);
    }
    const double stopped_s = diver.clock_s() - stop_start_s;
    if (stopped_s > 0.0) schedule.stops.push_back({diver.depth_m(), stopped_s});
  }
  diver.travel_to(0.0, SegmentPhase::ascent);
}

}  // namespace

DecoSchedule plan_decompression(const DecoSettings& settings, const std::vector<Level>& levels) {
  check_settings(settings);
  if (levels.empty()) throw PlanValueError("/levels", "a plan needs at least one level");
  DecoSchedule schedule;
  Diver diver(settings, &schedule.segments);
  run_levels(levels, diver);
  for (const auto& level : levels)
    schedule.max_depth_m = std::max(schedule.max_depth_m, level.depth_m);
  ascend(settings, diver, schedule);
  schedule.runtime_s = diver.clock_s();
  return schedule;
}

std::optional<int> no_decompression_limit_min(const DecoSettings& settings, double depth_m,
                                              int cap_min) {
  check_settings(settings);
  std::vector<ProfileSegment> segments;
  Diver diver(settings, &segments);
  diver.travel_to(depth_m, SegmentPhase::descent);
  if (diver.ceiling_m() > 0.0) return 0;
  int limit = 0;
  for (int minute = 1; minute <= cap_min; ++minute) {
    const double remaining_s = minute * 60.0 - diver.clock_s();
    if (remaining_s < 0.0) continue;  // still descending at this runtime
    diver.stay(remaining_s, SegmentPhase::level);
    if (diver.ceiling_m() > 0.0) return limit;
    limit = minute;
  }
  return std::nullopt;
}

}  // namespace divenav
