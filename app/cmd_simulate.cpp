// divenav simulate: writes a simulated log with its ground truth (docs/simulator.md).
#include <fmt/format.h>

#include <iostream>
#include <optional>

#include "command_registry.hpp"
#include "sim/field_conditions.hpp"
#include "sim/sensor_grade.hpp"
#include "sim/simulator.hpp"

namespace divenav::cli {
namespace {

Eigen::Vector2d parse_current(const std::string& text) {
  Eigen::Vector2d current;
  char comma = 0;
  if (std::sscanf(text.c_str(), "%lf%c%lf", &current.x(), &comma, &current.y()) != 3 ||
      comma != ',') {
    throw std::invalid_argument("--current needs EAST,NORTH in m/s, e.g. --current 0.2,-0.1");
  }
  return current;
}

struct SimulateOptions {
  std::string out;
  std::string scenario = "dive";
  std::uint64_t seed = 1;
  double rate_hz = 100.0;
  double duration_s = 0.0;
  std::string grade = "mems-good";
  std::optional<std::string> current;
  std::optional<std::string> family;
  bool no_mag = false;
  bool no_pressure = false;
};

void declare(CLI::App& app, SimulateOptions& o) {
  app.add_option("--out", o.out, "folder for log.csv, truth.csv and sensors.json")
      ->required()
      ->type_name("DIR");
  app.add_option("--scenario", o.scenario, "what the device does")
      ->check(CLI::IsMember(scenario_names()));
  app.add_option("--seed", o.seed, "random seed (the same seed gives the same log)")
      ->type_name("N");
  app.add_option("--rate", o.rate_hz, "sample rate in Hz")
      ->type_name("HZ")
      ->check(CLI::PositiveNumber);
  app.add_option("--duration", o.duration_s, "seconds (0 = the scenario's own length)")
      ->type_name("S")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--grade", o.grade, "sensor grade (noise, biases, misalignment)")
      ->check(CLI::IsMember(sensor_grade_names()));
  app.add_option("--current", o.current, "water current east and north in m/s")->type_name("E,N");
  app.add_option("--family", o.family,
                 "dive model family: field conditions or another motion model (docs/simulator.md)")
      ->check(CLI::IsMember(model_family_names()));
  app.add_flag("--no-mag", o.no_mag, "no magnetometer columns");
  app.add_flag("--no-pressure", o.no_pressure, "no pressure column");
}

int run_simulate(const SimulateOptions& o) {
  SimulationSettings settings;
  settings.scenario.name = o.scenario;
  settings.scenario.seed = o.seed;
  settings.scenario.duration_s = o.duration_s;
  if (const auto& name = o.family) apply_model_family(settings.scenario, *name);
  // A given current wins over the family's.
  if (const auto& current = o.current) settings.scenario.current_en_mps = parse_current(*current);
  settings.rate_hz = o.rate_hz;
  settings.grade = o.grade;
  settings.with_magnetometer = !o.no_mag;
  settings.with_pressure = !o.no_pressure;
  const Simulation simulation = simulate(settings);
  write_simulation(o.out, simulation);
  std::cout << fmt::format(
      "simulated {} (seed {}, {}, {:g} Hz, {:.2f} s, {} rows) -> {}/log.csv, truth.csv, "
      "sensors.json\n",
      settings.scenario.name, settings.scenario.seed, simulation.grade.name, settings.rate_hz,
      simulation.log.duration_s(), simulation.log.size(), o.out);
  return 0;
}

const CommandRegistration kRegistration{
    "simulate", make_command("simulate a device log with ground truth", declare, run_simulate)};

}  // namespace
}  // namespace divenav::cli
