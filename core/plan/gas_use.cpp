#include "plan/gas_use.hpp"

#include <algorithm>

namespace divenav {
namespace {

// ∫ p_amb dt over a segment (bar·min): the ambient pressure changes linearly along it.
double pressure_minutes(const ProfileSegment& s, const WaterColumn& water) {
  const double mean_bar =
      0.5 * (water.pressure_bar(s.start_depth_m) + water.pressure_bar(s.end_depth_m));
  return mean_bar * (s.end_s - s.start_s) / 60.0;
}

bool is_bottom(SegmentPhase phase) {
  return phase == SegmentPhase::descent || phase == SegmentPhase::level;
}

}  // namespace

std::vector<CylinderUse> plan_gas_use(const DecoSchedule& schedule,
                                      const std::vector<Cylinder>& cylinders,
                                      const WaterColumn& water, const GasUseSettings& settings) {
  std::vector<CylinderUse> use(cylinders.size());
  for (const auto& s : schedule.segments) {
    if (s.gas < 0 || static_cast<std::size_t>(s.gas) >= use.size()) continue;
    const double bar_min = pressure_minutes(s, water);
    const bool bottom = is_bottom(s.phase);
    use[s.gas].used_l += bar_min * (bottom ? settings.bottom_sac_l_min : settings.deco_sac_l_min);
    if (!bottom && s.gas == 0) {
      use[0].reserve_l += settings.reserve_sac_factor * settings.bottom_sac_l_min * bar_min;
    }
  }
  if (!use.empty()) {
    use[0].reserve_l += settings.reserve_sac_factor * settings.bottom_sac_l_min *
                        settings.problem_min * water.pressure_bar(schedule.max_depth_m);
  }
  // Deco gases: the rule of thirds, a reserve of half the planned use.
  for (std::size_t i = 1; i < use.size(); ++i) use[i].reserve_l = 0.5 * use[i].used_l;
  for (std::size_t i = 0; i < use.size(); ++i) {
    const Cylinder& c = cylinders[i];
    use[i].end_bar = c.pressure_bar - use[i].used_l / c.volume_l;
    use[i].reserve_bar = use[i].reserve_l / c.volume_l;
    use[i].below_reserve = use[i].end_bar < use[i].reserve_bar;
    use[i].empty = use[i].end_bar <= 0.0;
  }
  return use;
}

}  // namespace divenav
