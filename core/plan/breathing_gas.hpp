#pragma once
// A breathing gas (fractions of O2 and He, the rest N2) and its maximum operating depth.
#include <string>

#include "plan/water_column.hpp"

namespace divenav {

struct BreathingGas {
  double o2 = 0.21;
  double he = 0.0;

  [[nodiscard]] double n2() const { return 1.0 - o2 - he; }
  // "21/0" style label: air, EAN36, O2, Tx15/45.
  [[nodiscard]] std::string label() const;
};

// The gas's maximum operating depth for `ppo2_bar`, rounded to the nearest multiple of `step_m`
// (the stop grid), where Subsurface's planner places gas switches. The ppO2 at the rounded depth
// may exceed `ppo2_bar` by up to half a step's pressure (about 0.15 bar for O2 on a 3 m grid).
[[nodiscard]] double switch_depth_m(const BreathingGas& gas, double ppo2_bar,
                                    const WaterColumn& water, double step_m);

}  // namespace divenav
