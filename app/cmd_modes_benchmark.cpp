// divenav modes-benchmark: motion-mode and kick-count figures on simulated scenarios, the
// numbers of docs/benchmarks-signal.md. Each seed is simulated in memory, calibrated the way
// `divenav process` does (gyro and accelerometer from rest), and scored against its truth.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "command_registry.hpp"
#include "eval/simulated_mode_score.hpp"
#include "modes/learned_mode_classifier.hpp"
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
  std::string classifier = "rules";
  std::optional<std::string> model;
  // What-if changes to the rules (unset: the platform's defaults), e.g. to measure one change.
  std::optional<double> kick_lead_s;
  std::optional<double> kick_gyro_on_radps;
  std::optional<double> band_low_hz;
  std::optional<double> filter_span_s;
  std::optional<double> glide_probe_s;
  std::optional<double> glide_decel_mps2;
  std::optional<double> glide_shape_ratio;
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
  app.add_option("--classifier", o.classifier,
                 "rules (core/modes/mode_detector) or learned (the cv::ml forest)")
      ->check(CLI::IsMember({"rules", "learned"}))
      ->capture_default_str();
  app.add_option("--model", o.model,
                 "the learned classifier's model file (default: the shipped resources/modes/" +
                     std::string(kModeForestFile) + ")")
      ->type_name("FILE");
  app.add_option("--kick-lead", o.kick_lead_s, "rules: kick runs moved earlier by S")
      ->type_name("S");
  app.add_option("--kick-gyro-on", o.kick_gyro_on_radps, "rules: gyro activity a kick needs")
      ->type_name("RADPS");
  app.add_option("--band-low", o.band_low_hz, "rules: the kick band's lower edge")->type_name("HZ");
  app.add_option("--filter-span", o.filter_span_s, "rules: the kick band filter's span")
      ->type_name("S");
  app.add_option("--glide-probe", o.glide_probe_s, "rules: the glide probe's delay")
      ->type_name("S");
  app.add_option("--glide-decel", o.glide_decel_mps2, "rules: a coast's deceleration at the probe")
      ->type_name("MPS2");
  app.add_option("--glide-shape", o.glide_shape_ratio,
                 "rules: a coast keeps this fraction of its first 2 s deceleration at the probe")
      ->type_name("RATIO");
}

// The what-if options applied to the platform's settings.
void adjust(const ModesBenchmarkOptions& o, ModeSettings& s) {
  if (o.kick_lead_s) s.kick_lead_s = *o.kick_lead_s;
  if (o.kick_gyro_on_radps) s.kick_gyro_on_radps = *o.kick_gyro_on_radps;
  if (o.band_low_hz) s.features.band_low_hz = *o.band_low_hz;
  if (o.filter_span_s) s.features.filter_span_s = *o.filter_span_s;
  if (o.glide_probe_s) s.glide_probe_s = *o.glide_probe_s;
  if (o.glide_decel_mps2) s.glide_decel_mps2 = *o.glide_decel_mps2;
  if (o.glide_shape_ratio) s.glide_shape_ratio = *o.glide_shape_ratio;
}

std::optional<LearnedModeClassifier> load_classifier(const ModesBenchmarkOptions& o) {
  if (o.classifier != "learned") return std::nullopt;
  return LearnedModeClassifier::load(
      mode_model_path(o.model ? std::optional<std::filesystem::path>(*o.model) : std::nullopt,
                      "give --model FILE or set DIVENAV_MODES_DIR"));
}

int run_modes_benchmark(const ModesBenchmarkOptions& o) {
  SimulationSettings settings;
  settings.scenario.name = o.scenario;
  settings.grade = o.grade;
  settings.scenario.duration_s = o.duration_s;
  settings.rate_hz = o.rate_hz;
  const SeedRange seeds = parse_seed_range(o.seeds);
  const std::optional<LearnedModeClassifier> learned = load_classifier(o);
  ModeScoring scoring;
  scoring.adjust = [&o](ModeSettings& s) { adjust(o, s); };
  scoring.classifier = learned ? &*learned : nullptr;
  ModeScore total;
  for (std::uint64_t seed = seeds.first; seed <= seeds.last; ++seed) {
    settings.scenario.seed = seed;
    if (const auto& name = o.family) apply_model_family(settings.scenario, *name);
    const ModeScore score = score_simulated_modes(settings, scoring);
    if (o.verbose) {
      std::printf("seed %llu: accuracy %.2f%%, kicks %ld of %ld\n",
                  static_cast<unsigned long long>(seed), 100.0 * score.accuracy(),
                  score.detected_kicks, score.truth_kicks);
    }
    total.add(score);
  }
  std::cout << settings.scenario.name << (o.family ? ", family " + *o.family : std::string())
            << ", grade " << settings.grade << ", " << o.classifier << ", seeds " << seeds.first
            << "-" << seeds.last << fmt::format(", {:g} Hz\n\n", settings.rate_hz)
            << format_mode_score(total);
  return 0;
}

const CommandRegistration kRegistration{
    "modes-benchmark",
    make_command("score motion modes and kick counts on simulated scenarios against their truth",
                 declare, run_modes_benchmark)};

}  // namespace
}  // namespace divenav::cli
