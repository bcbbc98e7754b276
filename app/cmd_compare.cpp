// divenav compare: error of a reconstructed track against simulator truth.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "command_registry.hpp"
#include "eval/track_error.hpp"
#include "track/track_io.hpp"

namespace divenav::cli {
namespace {

struct CompareOptions {
  std::filesystem::path track;
  std::filesystem::path truth;
  double from_s = 0.0;
};

void declare(CLI::App& app, CompareOptions& o) {
  app.add_option("TRACK", o.track, "the reconstructed track.csv")
      ->required()
      ->type_name("TRACK.csv");
  app.add_option("TRUTH", o.truth, "the simulator's truth.csv")->required()->type_name("TRUTH.csv");
  app.add_option("--from", o.from_s, "score rows from this time on, in seconds")->type_name("S");
}

int run_compare(const CompareOptions& o) {
  const Track estimate = read_track_csv(o.track);
  const TruthTrack truth = read_truth_csv(o.truth);
  const TrackError e = compare_tracks(estimate, truth.track, o.from_s);
  std::printf(
      "rows %zu\ntruth_distance_m %.2f\nrms_horizontal_m %.3f\nfinal_horizontal_m %.3f\n"
      "max_horizontal_m %.3f\nrms_percent %.3f\nfinal_percent %.3f\ncoverage_95 %.4f\n"
      "heading_rms_deg %.3f\ndepth_rms_m %.4f\n",
      e.rows, e.truth_distance_m, e.rms_horizontal_m, e.final_horizontal_m, e.max_horizontal_m,
      e.rms_percent_of_distance, e.final_percent_of_distance, e.coverage_95, e.heading_rms_deg,
      e.depth_rms_m);
  return 0;
}

const CommandRegistration kRegistration{
    "compare", make_command("error of a track against simulator truth", declare, run_compare)};

}  // namespace
}  // namespace divenav::cli
