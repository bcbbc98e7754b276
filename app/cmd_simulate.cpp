// divenav simulate: writes a simulated log with its ground truth (docs/simulator.md).
#include <iostream>

#include "arguments.hpp"
#include "command_registry.hpp"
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

int run_simulate(const std::vector<std::string>& words) {
  const Arguments args(
      words, {"scenario", "seed", "rate", "duration", "grade", "out", "current", "family"},
      {"no-mag", "no-pressure"});
  const auto out = args.value("out");
  if (!out) throw std::invalid_argument("--out DIR is required");
  if (!args.positional().empty())
    throw std::invalid_argument("unexpected argument '" + args.positional()[0] + "'");
  SimulationSettings settings;
  settings.scenario.name = args.value_or("scenario", "dive");
  settings.scenario.seed = static_cast<std::uint64_t>(args.integer_or("seed", 1));
  settings.scenario.duration_s = args.number_or("duration", 0.0);
  if (const auto current = args.value("current"))
    settings.scenario.current_en_mps = parse_current(*current);
  if (const auto family_name = args.value("family")) {
    if (settings.scenario.name != "dive")
      throw std::invalid_argument("--family applies to the dive scenario only");
    const ModelFamily family =
        draw_model_family(*family_name, settings.scenario.seed, settings.scenario.duration_s);
    settings.scenario.field = family.conditions;
    if (!args.value("current")) settings.scenario.current_en_mps = family.start_current_en_mps;
  }
  settings.rate_hz = args.number_or("rate", 100.0);
  settings.grade = args.value_or("grade", "mems-good");
  settings.with_magnetometer = !args.flag("no-mag");
  settings.with_pressure = !args.flag("no-pressure");
  const Simulation simulation = simulate(settings);
  write_simulation(*out, simulation);
  std::cout << "simulated " << settings.scenario.name << " (seed " << settings.scenario.seed << ", "
            << simulation.grade.name << ", " << settings.rate_hz << " Hz, "
            << simulation.log.duration_s() << " s, " << simulation.log.size() << " rows) -> "
            << *out << "/log.csv, truth.csv, sensors.json\n";
  return 0;
}

const CommandRegistration kRegistration{
    "simulate",
    {"simulate a device log with ground truth",
     "divenav simulate --scenario static|circle|straight|corridor|dive [--seed N] [--rate HZ] "
     "[--duration S] [--grade ideal|phone|mems-good] [--current E,N] [--family NAME] [--no-mag] "
     "[--no-pressure] --out DIR (families: standard, askew, varying, gaps, anomaly, field, drag, "
     "drag-field; docs/simulator.md)",
     run_simulate}};

}  // namespace
}  // namespace divenav::cli
