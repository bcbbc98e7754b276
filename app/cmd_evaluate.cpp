// divenav evaluate: the dive-accuracy table of docs/benchmarks.md (issue 4).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iostream>
#include <optional>

#include "command_registry.hpp"
#include "eval/dive_evaluation.hpp"
#include "io/file_text.hpp"
#include "sim/field_conditions.hpp"

namespace divenav::cli {
namespace {

struct EvaluateOptions {
  long seeds = 20;
  long first_seed = 1001;  // never the seeds used while developing
  double duration_s = 2400.0;
  double rate_hz = 50.0;
  std::optional<std::string> grades;
  std::optional<std::string> out;
  std::string family = "standard";
  bool quiet = false;
  std::optional<double> stride_sigma_m;
  std::optional<double> current_walk;
};

void declare(CLI::App& app, EvaluateOptions& o) {
  app.add_option("--seeds", o.seeds, "how many simulated dives per grade")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  app.add_option("--first-seed", o.first_seed, "seed of the first dive (held out from tuning)")
      ->type_name("S");
  app.add_option("--duration", o.duration_s, "seconds per dive")->type_name("S");
  app.add_option("--rate", o.rate_hz, "sample rate in Hz")->type_name("HZ");
  app.add_option("--grades", o.grades, "sensor grades, comma-separated")
      ->type_name("GRADE,...")
      ->default_str(fmt::format("{}", fmt::join(DiveEvaluationSettings{}.grades, ",")));
  app.add_option("--out", o.out, "also write the markdown table here")->type_name("FILE");
  app.add_option("--family", o.family, "simulator model family (docs/simulator.md)")
      ->check(CLI::IsMember(model_family_names()));
  app.add_flag("--quiet", o.quiet, "no progress lines on stderr");
  app.add_option("--stride-sigma", o.stride_sigma_m,
                 "the stride prior's 1-sigma in m, instead of the default (noise-model fits)")
      ->type_name("M")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--current-walk", o.current_walk,
                 "the current's random walk in m/s/sqrt(s), instead of the default")
      ->type_name("V")
      ->check(CLI::NonNegativeNumber);
}

int run_evaluate(const EvaluateOptions& o) {
  DiveEvaluationSettings settings;
  for (long s = 0; s < o.seeds; ++s) {
    settings.seeds.push_back(static_cast<std::uint64_t>(o.first_seed + s));
  }
  settings.duration_s = o.duration_s;
  settings.rate_hz = o.rate_hz;
  settings.family = o.family;
  settings.stride_sigma_m = o.stride_sigma_m;
  settings.current_walk_mps_per_rts = o.current_walk;
  if (const auto& grades = o.grades) {
    settings.grades.clear();
    std::string rest = *grades;
    for (std::size_t comma; (comma = rest.find(',')) != std::string::npos;
         rest = rest.substr(comma + 1)) {
      settings.grades.push_back(rest.substr(0, comma));
    }
    settings.grades.push_back(rest);
  }
  const bool quiet = o.quiet;
  const auto results = evaluate_dives(settings, [quiet](const std::string& line) {
    if (!quiet) std::cerr << "evaluated " << line << "\n";
  });
  const std::string table = format_evaluation_markdown(results);
  std::cout << table;
  if (o.out) write_file_text(*o.out, table);
  return 0;
}

const CommandRegistration kRegistration{
    "evaluate",
    make_command("dive-accuracy experiment over many simulated dives", declare, run_evaluate)};

}  // namespace
}  // namespace divenav::cli
