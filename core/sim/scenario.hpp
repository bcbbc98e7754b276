#pragma once
// Named simulator scenarios (docs/simulator.md): static, circle, straight, corridor, dive.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/field_conditions.hpp"
#include "sim/kinematic_path.hpp"

namespace divenav {

struct ScenarioSettings {
  std::string name = "dive";
  std::uint64_t seed = 1;
  double duration_s = 0.0;  // 0 = the scenario's own default
  double internal_step_s = 0.0025;
  Eigen::Vector2d current_en_mps = Eigen::Vector2d::Zero();  // water current (dive only)
  FieldConditions field;  // mounting, changing stride and current, motion family (dive only)
};

struct Scenario {
  KinematicPath path;
  std::string platform = "diver";  // the motion model that fits: diver, vehicle, foot
  double stride_m = 0.0;           // diver's distance per kick cycle (dive only)
  Eigen::Vector3d current_enu_mps = Eigen::Vector3d::Zero();
  std::vector<double> fix_times_s;  // when the device is at the surface and sees GPS
  // Known initial conditions a real experiment would record (e.g. the seed's circle).
  std::map<std::string, std::string> log_metadata;
};

[[nodiscard]] std::vector<std::string> scenario_names();
// Throws std::invalid_argument for an unknown name or a duration the scenario cannot fill.
[[nodiscard]] Scenario make_scenario(const ScenarioSettings& settings);

// The dive of a model family (`divenav simulate --family`): the family's conditions drawn from the
// settings' seed and duration, and the current its dives start with. Throws std::invalid_argument
// for an unknown family or a scenario other than the dive.
void apply_model_family(ScenarioSettings& settings, const std::string& family);

// Individual generators (scenario.cpp dispatches).
[[nodiscard]] Scenario make_static_scenario(const ScenarioSettings& settings);
[[nodiscard]] Scenario make_circle_scenario(const ScenarioSettings& settings);
[[nodiscard]] Scenario make_board_scenario(const ScenarioSettings& settings, bool corridor);
[[nodiscard]] Scenario make_dive_scenario(const ScenarioSettings& settings);

}  // namespace divenav
