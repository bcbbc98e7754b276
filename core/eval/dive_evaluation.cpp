#include "eval/dive_evaluation.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "eval/track_error.hpp"
#include "math/rotation.hpp"
#include "pipeline/process.hpp"
#include "sim/field_conditions.hpp"
#include "sim/simulator.hpp"
#include "sim/truth_io.hpp"

namespace divenav {
namespace {

Simulation simulate_case(const DiveEvaluationSettings& settings, const std::string& grade,
                         std::uint64_t seed, bool with_current) {
  SimulationSettings sim;
  sim.scenario.name = "dive";
  sim.scenario.seed = seed;
  sim.scenario.duration_s = settings.duration_s;
  sim.rate_hz = settings.rate_hz;
  sim.grade = grade;
  const ModelFamily family = draw_model_family(settings.family, seed, settings.duration_s);
  sim.scenario.field = family.conditions;
  if (with_current && family.start_current_en_mps.norm() > 0.0) {
    sim.scenario.current_en_mps = family.start_current_en_mps;
  } else if (with_current) {
    std::mt19937_64 random(seed * 7919 + 3);
    const double direction = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(random);
    sim.scenario.current_en_mps =
        settings.current_speed_mps * Eigen::Vector2d(std::sin(direction), std::cos(direction));
  }
  return simulate(sim);
}

struct Accumulator {
  DiveCaseResult result;
  std::size_t rows = 0;
  double inside_rows = 0.0;
  std::vector<double> medians_sq;  // per dive
};

void score(Accumulator& acc, const Simulation& sim, const ProcessResult& processed,
           const Track& truth) {
  const TrackError error = compare_tracks(processed.track, truth);
  DiveCaseResult& r = acc.result;
  r.dives += 1;
  r.mean_rms_percent += error.rms_percent_of_distance;
  r.max_rms_percent = std::max(r.max_rms_percent, error.rms_percent_of_distance);
  r.mean_final_percent += error.final_percent_of_distance;
  r.mean_heading_rms_deg += error.heading_rms_deg;
  r.mean_distance_m += error.truth_distance_m;
  const double true_kicks = sim.truth.states.back().kick_count;
  r.mean_kick_error_percent +=
      100.0 * std::abs(static_cast<double>(processed.summary.kicks) - true_kicks) / true_kicks;
  acc.rows += error.rows;
  acc.inside_rows += error.coverage_95 * static_cast<double>(error.rows);
  acc.medians_sq.push_back(error.median_mahalanobis_sq);
}

ProcessResult process_case(Simulation& sim, const DiveCase& kase, std::uint64_t seed,
                           const DiveEvaluationSettings& evaluation) {
  ProcessSettings settings;
  settings.declination_deg = sim.settings.field.declination_deg;
  if (evaluation.stride_sigma_m)
    settings.dead_reckoning.stride_sigma_m = *evaluation.stride_sigma_m;
  if (evaluation.current_walk_mps_per_rts)
    settings.dead_reckoning.current_walk_mps_per_rts = *evaluation.current_walk_mps_per_rts;
  SensorLog log = sim.log;
  if (!kase.exit_fix) {
    log.fixes.resize(1);
    // A stride known to 5 %: the truth perturbed by a 5 % draw, with that σ.
    std::mt19937_64 random(seed * 104729 + 11);
    const double factor = 1.0 + 0.05 * std::normal_distribution<double>(0.0, 1.0)(random);
    settings.dead_reckoning.stride_m = sim.truth.stride_m * factor;
    settings.dead_reckoning.stride_sigma_m = 0.05 * sim.truth.stride_m;
    settings.stride_given = true;
  }
  return process_log(log, settings);
}

std::string current_label(const DiveCase& kase) {
  if (!kase.with_current) return "none";
  const bool turning = draw_model_family(kase.family, 1, 0.0).start_current_en_mps.norm() > 0.0;
  return turning ? "turning, growing" : "0.15 m/s";
}

}  // namespace

std::vector<DiveCaseResult> evaluate_dives(const DiveEvaluationSettings& settings,
                                           const EvaluationProgress& progress) {
  std::map<std::string, Accumulator> accumulators;
  std::vector<std::string> order;
  for (const std::string& grade : settings.grades) {
    for (const bool with_current : {false, true}) {
      for (const std::uint64_t seed : settings.seeds) {
        Simulation sim = simulate_case(settings, grade, seed, with_current);
        const Track truth = truth_track(sim);
        for (const bool exit_fix : {true, false}) {
          const DiveCase kase{settings.family, grade, with_current, exit_fix};
          const std::string key =
              grade + (with_current ? "/current" : "/still") + (exit_fix ? "/both" : "/entry");
          if (!accumulators.count(key)) order.push_back(key);
          Accumulator& acc = accumulators[key];
          acc.result.kase = kase;
          score(acc, sim, process_case(sim, kase, seed, settings), truth);
        }
        if (progress)
          progress(grade + (with_current ? " current" : " still") + " seed " +
                   std::to_string(seed));
      }
    }
  }
  std::vector<DiveCaseResult> results;
  for (const std::string& key : order) {
    Accumulator& acc = accumulators[key];
    DiveCaseResult r = acc.result;
    const double n = static_cast<double>(r.dives);
    r.mean_rms_percent /= n;
    r.mean_final_percent /= n;
    r.mean_heading_rms_deg /= n;
    r.mean_distance_m /= n;
    r.mean_kick_error_percent /= n;
    r.coverage_95 = acc.rows ? acc.inside_rows / static_cast<double>(acc.rows) : 0.0;
    std::vector<double>& m = acc.medians_sq;
    std::nth_element(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(m.size() / 2), m.end());
    r.median_mahalanobis_sq = m[m.size() / 2];
    results.push_back(r);
  }
  return results;
}

std::string format_evaluation_markdown(const std::vector<DiveCaseResult>& results) {
  const bool families = !results.empty() && results.front().kase.family != "standard";
  std::string out =
      std::string(families ? "| family " : "") +
      "| grade | current | fixes | dives | mean distance m | RMS error % of distance (mean / "
      "worst) | "
      "final error % | 95% ellipse coverage | median d² (honest: 1.39) | heading RMS ° | kick "
      "count "
      "error % |\n" +
      (families ? "|---" : "") + "|---|---|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  for (const DiveCaseResult& r : results) {
    if (families) out += "| " + r.kase.family + " ";
    std::snprintf(
        line, sizeof line,
        "| %s | %s | %s | %zu | %.0f | %.2f / %.2f | %.2f | %.1f %% | %.2f | %.1f | %.1f |\n",
        r.kase.grade.c_str(), current_label(r.kase).c_str(),
        r.kase.exit_fix ? "entry + exit" : "entry, stride ±5 %", r.dives, r.mean_distance_m,
        r.mean_rms_percent, r.max_rms_percent, r.mean_final_percent, 100.0 * r.coverage_95,
        r.median_mahalanobis_sq, r.mean_heading_rms_deg, r.mean_kick_error_percent);
    out += line;
  }
  return out;
}

}  // namespace divenav
