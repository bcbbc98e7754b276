#pragma once
// The `divenav-plan` JSON file (format in docs/planner.md): water, model, rates, stops, gases,
// levels and/or a navigation route. Every key is checked; an unknown key or a bad value is an
// InputError naming the file, line and column.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geo/georeference.hpp"
#include "plan/deco_schedule.hpp"
#include "plan/gas_use.hpp"
#include "plan/navigation_error_budget.hpp"
#include "plan/navigation_leg.hpp"

namespace divenav {

struct PlanRoute {
  std::optional<LatLon> origin;
  double stride_m = 1.0;
  double swim_mps = 0.4;
  WaterCurrent current;
  std::vector<NavLeg> legs;
  // What the plan states of its uncertainties (unset: from the device / diver profile, else 0).
  std::optional<double> heading_bias_deg;
  std::optional<double> heading_leg_deg;
  std::optional<double> stride_sd_m;
  std::optional<double> current_sigma_mps;
};

struct DivePlan {
  DecoSettings deco;
  std::vector<Cylinder> cylinders;  // one per deco.gases entry
  GasUseSettings gas;
  std::vector<Level> levels;  // from the file, or derived from the route's legs
  bool levels_from_route = false;
  std::optional<PlanRoute> route;
  std::optional<std::filesystem::path> device_profile;  // resolved against the plan's folder
  std::optional<std::filesystem::path> diver_profile;
};

// Throws InputError for a file that cannot be read or a value that is not allowed.
[[nodiscard]] DivePlan load_dive_plan(const std::filesystem::path& path);
[[nodiscard]] DivePlan parse_dive_plan(const std::string& text, const std::string& file,
                                       const std::filesystem::path& base_dir = {});

// Levels that follow the route: each leg at its depth for its swim time, the descent to the
// first leg and the travel between depths included.
[[nodiscard]] std::vector<Level> levels_from_route(const DecoSettings& deco,
                                                   const std::vector<LegSolution>& legs);

// Solves every leg of the route in turn (throws PlanValueError with the leg's pointer).
[[nodiscard]] std::vector<LegSolution> solve_route(const PlanRoute& route, double stride_m);

}  // namespace divenav

namespace divenav {

class PlanValueError;
// Turns a model's complaint about a value (its JSON pointer) into an InputError at the value's
// line and column in the plan file `text` read from `file`.
[[noreturn]] void throw_at_plan_value(const std::string& text, const std::string& file,
                                      const PlanValueError& error);

}  // namespace divenav
