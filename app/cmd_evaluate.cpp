// divenav evaluate: the dive-accuracy table of docs/benchmarks.md (issue 4).
#include <iostream>

#include "arguments.hpp"
#include "command_registry.hpp"
#include "eval/dive_evaluation.hpp"
#include "io/file_text.hpp"

namespace divenav::cli {
namespace {

int run_evaluate(const std::vector<std::string>& words) {
  const Arguments args(
      words, {"seeds", "first-seed", "duration", "rate", "out", "grades", "family"}, {"quiet"});
  DiveEvaluationSettings settings;
  const long count = args.integer_or("seeds", 20);
  const long first = args.integer_or("first-seed", 1001);  // never the seeds used while developing
  for (long s = 0; s < count; ++s) settings.seeds.push_back(static_cast<std::uint64_t>(first + s));
  settings.duration_s = args.number_or("duration", 2400.0);
  settings.rate_hz = args.number_or("rate", 50.0);
  settings.family = args.value_or("family", "standard");
  if (const auto grades = args.value("grades")) {
    settings.grades.clear();
    std::string rest = *grades;
    for (std::size_t comma; (comma = rest.find(',')) != std::string::npos;
         rest = rest.substr(comma + 1)) {
      settings.grades.push_back(rest.substr(0, comma));
    }
    settings.grades.push_back(rest);
  }
  const bool quiet = args.flag("quiet");
  const auto results = evaluate_dives(settings, [quiet](const std::string& line) {
    if (!quiet) std::cerr << "evaluated " << line << "\n";
  });
  const std::string table = format_evaluation_markdown(results);
  std::cout << table;
  if (const auto out = args.value("out")) write_file_text(*out, table);
  return 0;
}

const CommandRegistration kRegistration{
    "evaluate",
    {"dive-accuracy experiment over many simulated dives",
     "divenav evaluate [--seeds N] [--first-seed S] [--duration S] [--rate HZ] "
     "[--grades phone,mems-good] [--family NAME] [--out FILE] [--quiet]",
     run_evaluate}};

}  // namespace
}  // namespace divenav::cli
