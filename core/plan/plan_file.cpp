#include "plan/plan_file.hpp"

#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "plan/json_fields.hpp"
#include "plan/plan_error.hpp"

namespace divenav {
namespace {

void read_water(const JsonDocument& doc, DecoSettings& deco) {
  const std::string water = doc.text("/water", "salt", {"salt", "fresh"});
  deco.water.density_kg_l = doc.number("/salinity_kg_l", water == "salt" ? 1.03 : 1.00, 0.9, 1.1);
  deco.water.surface_pressure_bar =
      doc.number("/surface_pressure_hpa", 1013.25, 500.0, 1100.0) / 1000.0;
}

void read_model(const JsonDocument& doc, DecoSettings& deco) {
  doc.require_keys_within("/model", {"name", "gf_low", "gf_high"});
  (void)doc.text("/model/name", std::nullopt, {"buhlmann"});
  deco.gf.low = doc.number("/model/gf_low", std::nullopt, 1.0, 150.0) / 100.0;
  deco.gf.high = doc.number("/model/gf_high", std::nullopt, 1.0, 150.0) / 100.0;
  if (deco.gf.low > deco.gf.high)
    doc.fail_at_value("/model/gf_low", "model.gf_low must not exceed model.gf_high");
}

void read_rates(const JsonDocument& doc, DecoSettings& deco) {
  deco.descent_m_min = doc.number("/descent_m_min", 18.0, 0.1, 100.0);
  deco.ascent_m_min = doc.number("/ascent_m_min", 9.0, 0.1, 100.0);
  deco.ascent_last_6m_m_min = doc.number("/ascent_last_6m_m_min", deco.ascent_m_min, 0.1, 100.0);
  deco.stop_step_m = doc.number("/stop_step_m", 3.0, 0.5, 10.0);
  deco.last_stop_m = doc.number("/last_stop_m", 3.0, 1.0, 12.0);
  deco.deco_step_s = doc.number("/deco_step_s", 60.0, 1.0, 600.0);
  deco.switch_ppo2_bar = doc.number("/switch_ppo2_bar", 1.6, 0.5, 2.0);
  deco.switch_stop_s = doc.number("/switch_stop_s", 60.0, 0.0, 600.0);
}

void read_gas_settings(const JsonDocument& doc, GasUseSettings& gas) {
  if (doc.find("/sac_l_min")) {
    doc.require_keys_within("/sac_l_min", {"bottom", "deco"});
    gas.bottom_sac_l_min = doc.number("/sac_l_min/bottom", std::nullopt, 1.0, 100.0);
    gas.deco_sac_l_min = doc.number("/sac_l_min/deco", gas.bottom_sac_l_min, 1.0, 100.0);
  }
  if (doc.find("/reserve")) {
    doc.require_keys_within("/reserve", {"sac_factor", "problem_min"});
    gas.reserve_sac_factor = doc.number("/reserve/sac_factor", gas.reserve_sac_factor, 1.0, 10.0);
    gas.problem_min = doc.number("/reserve/problem_min", gas.problem_min, 0.0, 60.0);
  }
}

void read_gases(const JsonDocument& doc, DivePlan& plan) {
  const std::size_t n = doc.array_size("/gases", 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = "/gases/" + std::to_string(i);
    doc.require_keys_within(at, {"o2", "he", "cylinder_l", "pressure_bar"});
    BreathingGas gas;
    gas.o2 = doc.number(at + "/o2", std::nullopt, 0.05, 1.0);
    gas.he = doc.number(at + "/he", 0.0, 0.0, 0.95);
    if (gas.o2 + gas.he > 1.0 + 1e-9)
      doc.fail_at_value(at + "/he", readable_pointer(at) + ": o2 + he exceeds 1");
    plan.deco.gases.push_back(gas);
    plan.cylinders.push_back({doc.number(at + "/cylinder_l", std::nullopt, 0.1, 1000.0),
                              doc.number(at + "/pressure_bar", std::nullopt, 1.0, 400.0)});
  }
}

void read_levels(const JsonDocument& doc, DivePlan& plan) {
  const std::size_t n = doc.array_size("/levels", 1);
  double previous_min = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = "/levels/" + std::to_string(i);
    doc.require_keys_within(at, {"depth_m", "minutes"});
    Level level;
    level.depth_m = doc.number(at + "/depth_m", std::nullopt, 0.1, 300.0);
    const double minutes = doc.number(at + "/minutes", std::nullopt, 0.0, 6000.0);
    if (minutes <= previous_min && i > 0)
      doc.fail_at_value(at + "/minutes", "levels' minutes are runtimes and must increase");
    previous_min = minutes;
    level.runtime_end_s = minutes * 60.0;
    plan.levels.push_back(level);
  }
}

void read_uncertainty(const JsonDocument& doc, PlanRoute& route) {
  if (!doc.find("/route/uncertainty")) return;
  doc.require_keys_within("/route/uncertainty",
                          {"heading_bias_deg", "heading_leg_deg", "stride_sd_m", "current_mps"});
  route.heading_bias_deg = doc.optional_number("/route/uncertainty/heading_bias_deg", 0.0, 90.0);
  route.heading_leg_deg = doc.optional_number("/route/uncertainty/heading_leg_deg", 0.0, 90.0);
  route.stride_sd_m = doc.optional_number("/route/uncertainty/stride_sd_m", 0.0, 5.0);
  route.current_sigma_mps = doc.optional_number("/route/uncertainty/current_mps", 0.0, 5.0);
}

PlanRoute read_route(const JsonDocument& doc) {
  doc.require_keys_within("/route",
                          {"origin", "stride_m", "swim_mps", "current", "legs", "uncertainty"});
  PlanRoute route;
  if (doc.find("/route/origin")) {
    doc.require_keys_within("/route/origin", {"lat", "lon"});
    route.origin = LatLon{doc.number("/route/origin/lat", std::nullopt, -90.0, 90.0),
                          doc.number("/route/origin/lon", std::nullopt, -180.0, 180.0)};
  }
  route.stride_m = doc.number("/route/stride_m", 1.0, 0.05, 5.0);
  route.swim_mps = doc.number("/route/swim_mps", std::nullopt, 0.01, 5.0);
  if (doc.find("/route/current")) {
    doc.require_keys_within("/route/current", {"mps", "towards_deg"});
    route.current.speed_mps = doc.number("/route/current/mps", std::nullopt, 0.0, 5.0);
    route.current.towards_deg = doc.number("/route/current/towards_deg", 0.0, -360.0, 360.0);
  }
  const std::size_t n = doc.array_size("/route/legs", 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = "/route/legs/" + std::to_string(i);
    doc.require_keys_within(at, {"course_deg", "distance_m", "depth_m"});
    route.legs.push_back({doc.number(at + "/course_deg", std::nullopt, -360.0, 360.0),
                          doc.number(at + "/distance_m", std::nullopt, 0.1, 100000.0),
                          doc.number(at + "/depth_m", std::nullopt, 0.1, 300.0)});
  }
  read_uncertainty(doc, route);
  return route;
}

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& name) {
  const std::filesystem::path p(name);
  return p.is_absolute() || base.empty() ? p : base / p;
}

DivePlan read_plan(const JsonDocument& doc, const std::filesystem::path& base_dir) {
  doc.require_keys_within(
      "", {"divenav_plan",  "water",         "salinity_kg_l", "surface_pressure_hpa",
           "model",         "descent_m_min", "ascent_m_min",  "ascent_last_6m_m_min",
           "last_stop_m",   "stop_step_m",   "deco_step_s",   "switch_ppo2_bar",
           "switch_stop_s", "sac_l_min",     "reserve",       "gases",
           "levels",        "route",         "device",        "diver"});
  if (doc.number("/divenav_plan", std::nullopt, 1.0, 1.0) != 1.0)
    doc.fail_at_value("/divenav_plan", "only divenav_plan version 1 is known");
  DivePlan plan;
  read_water(doc, plan.deco);
  read_model(doc, plan.deco);
  read_rates(doc, plan.deco);
  read_gas_settings(doc, plan.gas);
  read_gases(doc, plan);
  if (doc.find("/route")) plan.route = read_route(doc);
  if (doc.find("/levels")) {
    read_levels(doc, plan);
  } else if (!plan.route) {
    doc.fail_at_value("", "a plan needs 'levels' or a 'route'");
  }
  if (doc.find("/device"))
    plan.device_profile = resolve(base_dir, doc.text("/device", std::nullopt));
  if (doc.find("/diver")) plan.diver_profile = resolve(base_dir, doc.text("/diver", std::nullopt));
  if (plan.levels.empty()) {
    try {
      plan.levels = levels_from_route(plan.deco, solve_route(*plan.route, plan.route->stride_m));
    } catch (const PlanValueError& error) {
      doc.fail_at_value(error.pointer(), error.what());
    }
    plan.levels_from_route = true;
  }
  return plan;
}

}  // namespace

std::vector<LegSolution> solve_route(const PlanRoute& route, double stride_m) {
  std::vector<LegSolution> legs;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < route.legs.size(); ++i) {
    const std::string where = "/route/legs/" + std::to_string(i);
    legs.push_back(
        solve_leg(route.legs[i], route.swim_mps, route.current, stride_m, at, where.c_str()));
    at = legs.back().end_en_m;
  }
  return legs;
}

std::vector<Level> levels_from_route(const DecoSettings& deco,
                                     const std::vector<LegSolution>& legs) {
  std::vector<Level> levels;
  double depth_m = 0.0, runtime_s = 0.0;
  for (const auto& leg : legs) {
    const double change_m = leg.depth_m - depth_m;
    runtime_s += change_m > 0.0 ? change_m / (deco.descent_m_min / 60.0)
                                : -change_m / (deco.ascent_m_min / 60.0);
    runtime_s += leg.time_s;
    depth_m = leg.depth_m;
    levels.push_back({leg.depth_m, runtime_s});
  }
  return levels;
}

DivePlan parse_dive_plan(const std::string& text, const std::string& file,
                         const std::filesystem::path& base_dir) {
  const JsonDocument doc(file, text);
  return read_plan(doc, base_dir);
}

DivePlan load_dive_plan(const std::filesystem::path& path) {
  return parse_dive_plan(read_file_text(path), path.string(), path.parent_path());
}

void throw_at_plan_value(const std::string& text, const std::string& file,
                         const PlanValueError& error) {
  const JsonDocument doc(file, text);
  doc.fail_at_value(error.pointer(), error.what());
}

}  // namespace divenav
