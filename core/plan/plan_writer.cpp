#include "plan/plan_writer.hpp"

#include <cmath>

#include "io/file_text.hpp"

namespace divenav {
namespace {

using nlohmann::json;

// The reader's "water" word is only a default for the density: the density is written too, so
// a brackish 1.015 survives the round trip.
void write_water(const DecoSettings& deco, json& out) {
  out["water"] = deco.water.density_kg_l >= 1.015 ? "salt" : "fresh";
  out["salinity_kg_l"] = deco.water.density_kg_l;
  out["surface_pressure_hpa"] = deco.water.surface_pressure_bar * 1000.0;
}

void write_rates(const DecoSettings& deco, json& out) {
  out["descent_m_min"] = deco.descent_m_min;
  out["ascent_m_min"] = deco.ascent_m_min;
  out["ascent_last_6m_m_min"] = deco.ascent_last_6m_m_min;
  out["last_stop_m"] = deco.last_stop_m;
  out["stop_step_m"] = deco.stop_step_m;
  out["deco_step_s"] = deco.deco_step_s;
  out["switch_ppo2_bar"] = deco.switch_ppo2_bar;
  out["switch_stop_s"] = deco.switch_stop_s;
}

json gases_json(const DivePlan& plan) {
  json gases = json::array();
  for (std::size_t i = 0; i < plan.deco.gases.size(); ++i) {
    const Cylinder cylinder = i < plan.cylinders.size() ? plan.cylinders[i] : Cylinder{};
    gases.push_back({{"o2", plan.deco.gases[i].o2},
                     {"he", plan.deco.gases[i].he},
                     {"cylinder_l", cylinder.volume_l},
                     {"pressure_bar", cylinder.pressure_bar}});
  }
  return gases;
}

json route_json(const PlanRoute& route) {
  json out = json::object();
  if (route.origin)
    out["origin"] = {{"lat", route.origin->lat_deg}, {"lon", route.origin->lon_deg}};
  out["stride_m"] = route.stride_m;
  out["swim_mps"] = route.swim_mps;
  out["current"] = {{"mps", route.current.speed_mps}, {"towards_deg", route.current.towards_deg}};
  json uncertainty = json::object();
  if (route.heading_bias_deg) uncertainty["heading_bias_deg"] = *route.heading_bias_deg;
  if (route.heading_leg_deg) uncertainty["heading_leg_deg"] = *route.heading_leg_deg;
  if (route.stride_sd_m) uncertainty["stride_sd_m"] = *route.stride_sd_m;
  if (route.current_sigma_mps) uncertainty["current_mps"] = *route.current_sigma_mps;
  if (!uncertainty.empty()) out["uncertainty"] = uncertainty;
  json legs = json::array();
  for (const NavLeg& leg : route.legs) {
    legs.push_back(
        {{"course_deg", leg.course_deg}, {"distance_m", leg.distance_m}, {"depth_m", leg.depth_m}});
  }
  out["legs"] = legs;
  return out;
}

}  // namespace

json dive_plan_json(const DivePlan& plan) {
  json out = {{"divenav_plan", 1}};
  write_water(plan.deco, out);
  out["model"] = {{"name", "buhlmann"},
                  {"gf_low", plan.deco.gf.low * 100.0},
                  {"gf_high", plan.deco.gf.high * 100.0}};
  write_rates(plan.deco, out);
  out["sac_l_min"] = {{"bottom", plan.gas.bottom_sac_l_min}, {"deco", plan.gas.deco_sac_l_min}};
  out["reserve"] = {{"sac_factor", plan.gas.reserve_sac_factor},
                    {"problem_min", plan.gas.problem_min}};
  out["gases"] = gases_json(plan);
  if (!plan.levels_from_route && !plan.levels.empty()) {
    json levels = json::array();
    for (const Level& level : plan.levels)
      levels.push_back({{"depth_m", level.depth_m}, {"minutes", level.runtime_end_s / 60.0}});
    out["levels"] = levels;
  }
  if (plan.route) out["route"] = route_json(*plan.route);
  if (plan.device_profile) out["device"] = plan.device_profile->string();
  if (plan.diver_profile) out["diver"] = plan.diver_profile->string();
  return out;
}

std::string format_dive_plan(const DivePlan& plan) {
  return dive_plan_json(plan).dump(2) + "\n";
}

void write_dive_plan(const std::filesystem::path& path, const DivePlan& plan) {
  write_file_text(path, format_dive_plan(plan));
}

}  // namespace divenav
