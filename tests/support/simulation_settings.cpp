#include "support/simulation_settings.hpp"

namespace divenav::test {

SimulationSettings simulation_settings(const std::string& scenario, const std::string& grade,
                                       double duration_s, double rate_hz, std::uint64_t seed) {
  SimulationSettings settings;
  settings.scenario.name = scenario;
  settings.scenario.seed = seed;
  settings.scenario.duration_s = duration_s;
  settings.grade = grade;
  settings.rate_hz = rate_hz;
  return settings;
}

}  // namespace divenav::test
