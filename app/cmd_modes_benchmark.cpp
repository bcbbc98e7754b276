// divenav modes-benchmark: motion-mode and kick-count figures on simulated scenarios, the
// numbers of docs/benchmarks-signal.md. Each seed is simulated in memory, calibrated the way
// `divenav process` does (gyro and accelerometer from rest), and scored against its truth.
#include <cstdio>
#include <iostream>

#include "arguments.hpp"
#include "command_registry.hpp"
#include "eval/simulated_mode_score.hpp"
#include "seed_range.hpp"

namespace divenav::cli {
namespace {

int run_modes_benchmark(const std::vector<std::string>& words) {
  const Arguments args(words, {"scenario", "grade", "seeds", "duration", "rate"}, {"verbose"});
  if (!args.positional().empty()) {
    throw std::invalid_argument("unexpected argument '" + args.positional()[0] + "'");
  }
  SimulationSettings settings;
  settings.scenario.name = args.value_or("scenario", "dive");
  settings.grade = args.value_or("grade", "mems-good");
  settings.scenario.duration_s = args.number_or("duration", 0.0);
  settings.rate_hz = args.number_or("rate", 100.0);
  const SeedRange seeds = parse_seed_range(args.value_or("seeds", "101-120"));
  ModeScore total;
  for (std::uint64_t seed = seeds.first; seed <= seeds.last; ++seed) {
    settings.scenario.seed = seed;
    const ModeScore score = score_simulated_modes(settings);
    if (args.flag("verbose")) {
      std::printf("seed %llu: accuracy %.2f%%, kicks %ld of %ld\n",
                  static_cast<unsigned long long>(seed), 100.0 * score.accuracy(),
                  score.detected_kicks, score.truth_kicks);
    }
    total.add(score);
  }
  std::cout << settings.scenario.name << ", grade " << settings.grade << ", seeds " << seeds.first
            << "-" << seeds.last << ", " << settings.rate_hz << " Hz\n\n"
            << format_mode_score(total);
  return 0;
}

const CommandRegistration kRegistration{
    "modes-benchmark",
    {"score motion modes and kick counts on simulated scenarios against their truth",
     "divenav modes-benchmark [--scenario dive|straight|corridor] [--grade ideal|phone|mems-good] "
     "[--seeds FIRST-LAST] [--duration S] [--rate HZ] [--verbose]",
     run_modes_benchmark}};

}  // namespace
}  // namespace divenav::cli
