#pragma once
// Rehearsal of a planned route: the project's simulator swims the plan (the headings to steer,
// the kicks at the planned cadence, the planned current), its sensor model writes a log, and the
// pipeline reconstructs it as it would a real dive. Per leg: the planned turn point, where the
// simulated diver really was (simulator truth) and where the reconstruction puts it, each from
// where the first leg starts (the drift at the surface and on the descent is not in the plan).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/process.hpp"
#include "plan/plan_outcome.hpp"
#include "sim/simulator.hpp"

namespace divenav {

struct RehearsalSettings {
  std::string grade = "mems-good";
  double rate_hz = 50.0;
  std::uint64_t seed = 1;
};

struct LegRehearsal {
  double end_s = 0.0;  // log time of the turn point
  Eigen::Vector2d planned_en_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d true_en_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d reconstructed_en_m = Eigen::Vector2d::Zero();
  double predicted_semi_major_m = 0.0;  // the plan's 95 % ellipse at this turn point
  bool truth_inside_predicted = false;  // true − planned inside that ellipse
};

struct Rehearsal {
  Simulation simulation;
  ProcessResult reconstruction;
  std::vector<LegRehearsal> legs;
};

// Throws std::invalid_argument for a plan without a route.
[[nodiscard]] Rehearsal rehearse_plan(const DivePlan& plan, const PlanOutcome& outcome,
                                      const RehearsalSettings& settings);

}  // namespace divenav
