#pragma once
// The dive-accuracy experiment of issue 4: many simulated dives (seeds × grades × current), each
// reconstructed with entry+exit fixes and with the entry fix only (stride then known to 5 %),
// scored against the truth. `divenav evaluate` prints the table for docs/benchmarks.md.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace divenav {

struct DiveEvaluationSettings {
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> grades{"phone", "mems-good"};
  double duration_s = 2400.0;
  double rate_hz = 50.0;
  double current_speed_mps = 0.15;  // "with current" dives: this speed, direction drawn per seed
  // The simulator's model family (sim/field_conditions.hpp); a family with its own current
  // (turning and growing) uses it for the "with current" dives.
  std::string family = "standard";
  // The noise model under test, when not the pipeline's defaults (scripts/ellipse_fit.sh, the
  // development fit of docs/position.md): the stride prior's σ (dives with an exit fix) and the
  // current's random walk.
  std::optional<double> stride_sigma_m;
  std::optional<double> current_walk_mps_per_rts;
};

struct DiveCase {
  std::string family = "standard";
  std::string grade;
  bool with_current = false;
  bool exit_fix = true;  // false: entry fix only, stride known to 5 %
};

struct DiveCaseResult {
  DiveCase kase;
  std::size_t dives = 0;
  double mean_rms_percent = 0.0;
  double max_rms_percent = 0.0;
  double mean_final_percent = 0.0;
  double coverage_95 = 0.0;  // over all rows of all dives
  // The dives' median squared Mahalanobis distance (TrackError), their median: 1.39 when the
  // ellipses are honest, below when they are wider than the errors.
  double median_mahalanobis_sq = 0.0;
  double mean_heading_rms_deg = 0.0;
  double mean_distance_m = 0.0;
  double mean_kick_error_percent = 0.0;  // |estimated − true| / true
};

using EvaluationProgress = std::function<void(const std::string& line)>;

[[nodiscard]] std::vector<DiveCaseResult> evaluate_dives(const DiveEvaluationSettings& settings,
                                                         const EvaluationProgress& progress = {});

[[nodiscard]] std::string format_evaluation_markdown(const std::vector<DiveCaseResult>& results);

}  // namespace divenav
