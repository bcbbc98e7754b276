#pragma once
// The gas a planned profile uses from each cylinder, and whether what is left covers the reserve
// ("rock bottom"): the gas two divers need, breathing `reserve_sac_factor` times the SAC (two
// divers, stressed), to solve a problem for `problem_min` at the deepest point and then make the
// planned ascent on that cylinder (the bottom gas, cylinder 0); a deco gas keeps a third in
// reserve (rule of thirds: half its planned use). SAC is in litres per minute at 1 bar, so a
// cylinder of V litres at P bar holds V·P litres (ideal gas); the bottom SAC applies to descent and
// levels, the deco SAC to ascent and stops.
#include <string>
#include <vector>

#include "plan/deco_schedule.hpp"

namespace divenav {

struct Cylinder {
  double volume_l = 12.0;
  double pressure_bar = 200.0;  // at the start of the dive
};

struct GasUseSettings {
  double bottom_sac_l_min = 20.0;
  double deco_sac_l_min = 17.0;
  // Subsurface's planner defaults: SAC factor 4 (2 divers x 2), problem-solving time 4 min.
  double reserve_sac_factor = 4.0;
  double problem_min = 4.0;
};

struct CylinderUse {
  double used_l = 0.0;
  double end_bar = 0.0;
  double reserve_l = 0.0;
  double reserve_bar = 0.0;
  bool below_reserve = false;  // end pressure under the reserve: the plan needs more gas
  bool empty = false;          // the plan breathes the cylinder dry
};

// `cylinders[i]` holds `settings.gases[i]` of the schedule's DecoSettings.
[[nodiscard]] std::vector<CylinderUse> plan_gas_use(const DecoSchedule& schedule,
                                                    const std::vector<Cylinder>& cylinders,
                                                    const WaterColumn& water,
                                                    const GasUseSettings& settings);

}  // namespace divenav
