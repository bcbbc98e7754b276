#include "plan/breathing_gas.hpp"

#include <cmath>
#include <cstdio>

namespace divenav {

std::string BreathingGas::label() const {
  const long o2_pct = std::lround(o2 * 100.0);
  const long he_pct = std::lround(he * 100.0);
  if (he_pct > 0) return "Tx" + std::to_string(o2_pct) + "/" + std::to_string(he_pct);
  if (o2_pct == 100) return "O2";
  if (o2_pct == 21) return "air";
  return "EAN" + std::to_string(o2_pct);
}

double switch_depth_m(const BreathingGas& gas, double ppo2_bar, const WaterColumn& water,
                      double step_m) {
  const double mod_m = water.depth_m(ppo2_bar / gas.o2);
  if (mod_m <= 0.0) return 0.0;
  // Rounded to the nearest step as Subsurface's gas_mod does: O2 at 1.6 bar (MOD 5.8 m in salt
  // water) switches at 6 m, where its ppO2 is 1.62 bar; EAN36 (MOD 34.0 m) at 33 m.
  return std::round(mod_m / step_m) * step_m;
}

}  // namespace divenav
