#include "sim/scenario.hpp"

#include <stdexcept>

namespace divenav {

std::vector<std::string> scenario_names() {
  return {"static", "circle", "straight", "corridor", "dive"};
}

Scenario make_scenario(const ScenarioSettings& settings) {
  if (settings.duration_s < 0.0) throw std::invalid_argument("duration must not be negative");
  if (settings.name == "static") return make_static_scenario(settings);
  if (settings.name == "circle") return make_circle_scenario(settings);
  if (settings.name == "straight") return make_board_scenario(settings, false);
  if (settings.name == "corridor") return make_board_scenario(settings, true);
  if (settings.name == "dive") return make_dive_scenario(settings);
  throw std::invalid_argument("unknown scenario '" + settings.name +
                              "' (known: static, circle, straight, corridor, dive)");
}

void apply_model_family(ScenarioSettings& settings, const std::string& family) {
  if (settings.name != "dive")
    throw std::invalid_argument("--family applies to the dive scenario only");
  const ModelFamily drawn = draw_model_family(family, settings.seed, settings.duration_s);
  settings.field = drawn.conditions;
  settings.current_en_mps = drawn.start_current_en_mps;
}

}  // namespace divenav
