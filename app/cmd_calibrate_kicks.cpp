// divenav calibrate-kicks (LOG | --kicks N1,N2,...) --line M --out DIVER.json: the diver's
// metres per kick from an out-and-back swim over a known line, from the log of the swim (the
// pipeline counts the kicks of each leg) or from the counts the diver made, saved as a diver
// profile that `divenav plan --diver` and `divenav process --diver` read.
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "arguments.hpp"
#include "command_registry.hpp"
#include "io/log_reader.hpp"
#include "plan/kick_calibration.hpp"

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
  const auto kicks = args.value("kicks");
  const auto out = args.value("out");
  if (!out || !args.value("line")) throw std::invalid_argument("--line and --out are required");
  if (kicks.has_value() == (args.positional().size() == 1) || args.positional().size() > 1)
    throw std::invalid_argument("give either one LOG or --kicks");
  const double line_m = args.number_or("line", 0.0);
  DiverProfile profile;
  if (kicks) {
    profile = stride_from_kick_counts(line_m, parse_counts(*kicks));
    profile.source = "kick counts over a " + *args.value("line") + " m line";
  } else {
    const std::string log_path = args.positional()[0];
    const ProcessResult result = process_log(read_sensor_log(log_path), ProcessSettings{});
    const double stride_m =
        result.summary.stride_m.value_or(ProcessSettings{}.dead_reckoning.stride_m);
    profile = calibrate_kicks_from_track(result.track, stride_m, line_m);
    profile.source = log_path + " over a " + *args.value("line") + " m line";
  }
  profile.source = args.value_or("source", profile.source);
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
     "divenav calibrate-kicks (LOG | --kicks N1,N2[,...]) --line METRES --out DIVER.json"
     " [--source TEXT]",
     run_calibrate_kicks}};

}  // namespace
}  // namespace divenav::cli
