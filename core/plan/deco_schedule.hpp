#pragma once
// The decompression schedule of a planned dive: the bottom levels as given, then an ascent on the
// Bühlmann ZHL-16C ceiling with gradient factors (buhlmann_tissues.hpp), stopping on the stop
// grid and switching to each deco gas at its switch depth. Conventions follow Subsurface's
// planner (core/planner.cpp) so its test figures can be checked: stops end when the runtime is a
// multiple of the stop step, a gas switch holds the diver at least `switch_stop_s` at the switch
// depth, the ascent slows to its last-6-m rate at 6 m, GF low is anchored at the deepest GF-low
// ceiling of the dive but never shallower than 1 bar below the surface (Subsurface's
// gf_low_position_min).
#include <optional>
#include <vector>

#include "plan/breathing_gas.hpp"
#include "plan/buhlmann_tissues.hpp"
#include "plan/water_column.hpp"

namespace divenav {

struct DecoSettings {
  WaterColumn water;
  GradientFactors gf;
  double descent_m_min = 18.0;
  double ascent_m_min = 9.0;
  double ascent_last_6m_m_min = 9.0;
  double last_stop_m = 3.0;
  double stop_step_m = 3.0;
  double deco_step_s = 60.0;
  double switch_ppo2_bar = 1.6;
  double switch_stop_s = 60.0;
  std::vector<BreathingGas> gases;  // [0] is the bottom gas, the rest deco gases
};

struct Level {
  double depth_m = 0.0;
  double runtime_end_s = 0.0;  // runtime at the end of this level, travel to it included
};

enum class SegmentPhase { descent, level, ascent, stop };

struct ProfileSegment {
  double start_s = 0.0;
  double end_s = 0.0;
  double start_depth_m = 0.0;
  double end_depth_m = 0.0;
  int gas = 0;  // index into DecoSettings::gases
  SegmentPhase phase = SegmentPhase::level;
};

struct DecoStop {
  double depth_m = 0.0;
  double duration_s = 0.0;
};

struct GasSwitch {
  double depth_m = 0.0;
  double runtime_s = 0.0;
  int gas = 0;
};

struct DecoSchedule {
  std::vector<ProfileSegment> segments;
  std::vector<DecoStop> stops;
  std::vector<GasSwitch> switches;
  double runtime_s = 0.0;
  double max_depth_m = 0.0;
};

// Throws PlanValueError (pointer "/levels/i/..." or "/gases") for a level that cannot be
// reached in its runtime, no gas, or a deco that does not clear within 48 h.
[[nodiscard]] DecoSchedule plan_decompression(const DecoSettings& settings,
                                              const std::vector<Level>& levels);

// The no-decompression limit at `depth_m` on the bottom gas: the longest runtime (whole
// minutes, descent included) that still allows a direct ascent to the surface without a stop,
// i.e. while the ceiling is still at the surface. As dive computers show it, the off-gassing
// during the ascent is not credited (a few minutes conservative at 18-30 m).
// nullopt when it exceeds `cap_min` (the depth is too shallow for a limit to matter).
[[nodiscard]] std::optional<int> no_decompression_limit_min(const DecoSettings& settings,
                                                            double depth_m, int cap_min = 300);

}  // namespace divenav
