#pragma once
// Everything `divenav plan` computes from a plan: the decompression schedule and no-stop limit,
// the gas per cylinder, the solved route legs and their error ellipses; and how it is written
// (plan.json, route.gpx).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "plan/diver_profile.hpp"
#include "plan/plan_file.hpp"

namespace divenav {

// What comes from outside the plan file: the device's compass error (from its profile) and the
// diver's kick calibration. The plan's own values win where it states them.
struct PlanInputs {
  std::optional<double> device_heading_sigma_deg;
  std::optional<DiverProfile> diver;
};

struct PlanOutcome {
  DecoSchedule deco;
  std::optional<int> ndl_min;  // nullopt: over 300 min
  std::vector<CylinderUse> gas;
  std::vector<LegSolution> legs;
  std::vector<TurnPointError> ellipses;  // one per leg, at its end
  NavUncertainty uncertainty;            // as used
  double stride_m = 0.0;
  std::vector<std::string> warnings;
};

// Throws PlanValueError (with the offending value's JSON pointer) where the models refuse.
[[nodiscard]] PlanOutcome evaluate_plan(const DivePlan& plan, const PlanInputs& inputs);

[[nodiscard]] nlohmann::json plan_outcome_json(const DivePlan& plan, const PlanOutcome& outcome);

// GPX 1.1 with the route as <rte> (one <rtept> per turn point) and the same points as <wpt>;
// needs the route's origin. Returns nullopt when the plan has no route or no origin.
[[nodiscard]] std::optional<std::string> route_gpx(const DivePlan& plan,
                                                   const PlanOutcome& outcome);

}  // namespace divenav
