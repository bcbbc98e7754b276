// divenav modes-benchmark: motion-mode and kick-count figures on simulated scenarios, the
// numbers of docs/benchmarks-signal.md. Each seed is simulated in memory, calibrated the way
// `divenav process` does (gyro and accelerometer from rest), and scored against its truth.
#include <fmt/format.h>

#include <cstdio>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "command_registry.hpp"
#include "eval/simulated_mode_score.hpp"
#include "seed_range.hpp"
#include "sim/field_conditions.hpp"
#include "sim/scenario.hpp"
#include "sim/sensor_grade.hpp"

namespace divenav::cli {
namespace {

struct ModesBenchmarkOptions {
  std::string scenario = "dive";
  std::string grade = "mems-good";
  std::optional<std::string> family;
  std::string seeds = "101-120";
  double duration_s = 0.0;
  double rate_hz = 100.0;
  bool verbose = false;
};

void declare(CLI::App& app, ModesBenchmarkOptions& o) {
  app.add_option("--scenario", o.scenario, "simulated scenario")
      ->check(CLI::IsMember({"dive", "straight", "corridor"}));
  app.add_option("--grade", o.grade, "simulated sensor grade")
      ->check(CLI::IsMember(sensor_grade_names()));
  app.add_option("--family", o.family,
                 "dive model family (docs/simulator.md): field conditions or the other motion "
                 "model, drawn per seed")
      ->check(CLI::IsMember(model_family_names()));
  app.add_option("--seeds", o.seeds, "simulation seeds, FIRST-LAST or one seed")
      ->type_name("FIRST-LAST");
  app.add_option("--duration", o.duration_s, "simulated seconds (0 = the scenario's own)")
      ->type_name("S")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--rate", o.rate_hz, "sample rate in Hz")
      ->type_name("HZ")
      ->check(CLI::PositiveNumber);
  app.add_flag("--verbose", o.verbose, "one line per seed");
}

int run_modes_benchmark(const ModesBenchmarkOptions& o) {
  SimulationSettings settings;
  settings.scenario.name = o.scenario;
  settings.grade = o.grade;
  settings.scenario.duration_s = o.duration_s;
  settings.rate_hz = o.rate_hz;
  const SeedRange seeds = parse_seed_range(o.seeds);
  ModeScore total;
  for (std::uint64_t seed = seeds.first; seed <= seeds.last; ++seed) {
    settings.scenario.seed = seed;
    if (const auto& name = o.family) apply_model_family(settings.scenario, *name);
    const ModeScore score = score_simulated_modes(settings);
    if (o.verbose) {
      std::printf("seed %llu: accuracy %.2f%%, kicks %ld of %ld\n",
                  static_cast<unsigned long long>(seed), 100.0 * score.accuracy(),
                  score.detected_kicks, score.truth_kicks);
    }
    total.add(score);
  }
  std::cout << settings.scenario.name << (o.family ? ", family " + *o.family : std::string())
            << ", grade " << settings.grade << ", seeds " << seeds.first << "-" << seeds.last
            << fmt::format(", {:g} Hz\n\n", settings.rate_hz) << format_mode_score(total);
  return 0;
}

const CommandRegistration kRegistration{
    "modes-benchmark",
    make_command("score motion modes and kick counts on simulated scenarios against their truth",
                 declare, run_modes_benchmark)};

}  // namespace
}  // namespace divenav::cli
