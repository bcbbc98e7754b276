// divenav calibrate-kicks --line M --kicks N1,N2,... --out DIVER.json: the diver's metres per
// kick from an out-and-back swim over a known line (the kick counts of each leg, as divers are
// taught to count them), saved as a diver profile that `divenav plan --diver` reads.
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "arguments.hpp"
#include "command_registry.hpp"
#include "plan/diver_profile.hpp"

namespace divenav::cli {
namespace {

std::vector<double> parse_counts(const std::string& text) {
  std::vector<double> counts;
  std::stringstream in(text);
  for (std::string word; std::getline(in, word, ',');) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size() || !(value > 0.0))
      throw std::invalid_argument("--kicks needs positive numbers separated by commas, got '" +
                                  word + "'");
    counts.push_back(value);
  }
  return counts;
}

int run_calibrate_kicks(const std::vector<std::string>& words) {
  const Arguments args(words, {"line", "kicks", "out", "source"}, {});
  if (!args.positional().empty()) throw std::invalid_argument("no positional arguments");
  const auto kicks = args.value("kicks");
  const auto out = args.value("out");
  if (!kicks || !out || !args.value("line"))
    throw std::invalid_argument("--line, --kicks and --out are required");
  DiverProfile profile = stride_from_kick_counts(args.number_or("line", 0.0), parse_counts(*kicks));
  profile.source = args.value_or("source", "kick counts over a " + *args.value("line") + " m line");
  if (profile.legs_kicks.size() < 2)
    std::printf("warning: one leg gives no spread; swim the line out and back\n");
  save_diver_profile(*out, profile);
  std::printf("stride %.3f m per kick, spread %.3f m over %zu legs: %s\n", profile.stride_m,
              profile.stride_sd_m, profile.legs_kicks.size(), out->c_str());
  return 0;
}

const CommandRegistration kRegistration{
    "calibrate-kicks",
    {"diver's metres per kick from an out-and-back swim over a known line (diver profile)",
     "divenav calibrate-kicks --line METRES --kicks N1,N2[,...] --out DIVER.json [--source TEXT]",
     run_calibrate_kicks}};

}  // namespace
}  // namespace divenav::cli
