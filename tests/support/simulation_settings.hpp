#pragma once
// The simulator's settings most tests vary: scenario, sensor grade, length, rate and seed.
#include <cstdint>
#include <string>

#include "sim/simulator.hpp"

namespace divenav::test {

// duration_s 0 = the scenario's own length.
[[nodiscard]] SimulationSettings simulation_settings(const std::string& scenario,
                                                     const std::string& grade, double duration_s,
                                                     double rate_hz, std::uint64_t seed);

}  // namespace divenav::test
