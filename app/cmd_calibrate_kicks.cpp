// divenav calibrate-kicks (LOG | --kicks N1,N2,...) --line M --out DIVER.json: the diver's
// metres per kick from an out-and-back swim over a known line, from the log of the swim (the
// pipeline counts the kicks of each leg) or from the counts the diver made, saved as a diver
// profile that `divenav plan --diver` and `divenav process --diver` read.
#include <cstdio>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "command_registry.hpp"
#include "io/log_reader.hpp"
#include "plan/kick_calibration.hpp"

namespace divenav::cli {
namespace {

struct CalibrateKicksOptions {
  std::optional<std::string> log;
  std::vector<double> kicks;
  double line_m = 0.0;
  std::string out;
  std::optional<std::string> source;
};

void declare(CLI::App& app, CalibrateKicksOptions& o) {
  auto* log = app.add_option("LOG", o.log, "the log of an out-and-back swim over the line")
                  ->type_name("FILE");
  app.add_option("--kicks", o.kicks, "or the kicks counted on each leg")
      ->type_name("N1,N2,...")
      ->delimiter(',')
      ->check(CLI::PositiveNumber)
      ->excludes(log);
  app.add_option("--line", o.line_m, "the line's length in metres")
      ->required()
      ->check(CLI::PositiveNumber)
      ->type_name("M");
  app.add_option("--out", o.out, "the diver profile to write")->required()->type_name("DIVER.json");
  app.add_option("--source", o.source, "where the calibration comes from (text)");
}

int run_calibrate_kicks(const CalibrateKicksOptions& o) {
  if (!o.log && o.kicks.empty()) throw std::invalid_argument("give a LOG or --kicks");
  const std::string line = fmt::format("{:g}", o.line_m);
  DiverProfile profile;
  if (!o.log) {
    profile = stride_from_kick_counts(o.line_m, o.kicks);
    profile.source = "kick counts over a " + line + " m line";
  } else {
    const ProcessResult result = process_log(read_sensor_log(*o.log), ProcessSettings{});
    const double stride_m =
        result.summary.stride_m.value_or(ProcessSettings{}.dead_reckoning.stride_m);
    profile = calibrate_kicks_from_track(result.track, stride_m, o.line_m);
    profile.source = *o.log + " over a " + line + " m line";
  }
  if (o.source) profile.source = *o.source;
  if (profile.legs_kicks.size() < 2)
    std::printf("warning: one leg gives no spread; swim the line out and back\n");
  save_diver_profile(o.out, profile);
  std::printf("stride %.3f m per kick, spread %.3f m over %zu legs: %s\n", profile.stride_m,
              profile.stride_sd_m, profile.legs_kicks.size(), o.out.c_str());
  return 0;
}

const CommandRegistration kRegistration{
    "calibrate-kicks",
    make_command("diver's metres per kick from an out-and-back swim over a known line (diver "
                 "profile)",
                 declare, run_calibrate_kicks)};

}  // namespace
}  // namespace divenav::cli
