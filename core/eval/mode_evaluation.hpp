#pragma once
// Scores detected motion modes and kick cycles against ground truth (the simulator's truth.csv
// columns `mode` and `kicks`): a confusion matrix over rows, sample accuracy, and the kick count
// error. Accumulates over many logs so a benchmark can report one table per scenario and grade.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "modes/motion_mode.hpp"

namespace divenav {

struct ModeScore {
  // counts[truth][detected], indexed by MotionMode (unknown, rest, kick, glide).
  std::array<std::array<std::size_t, 4>, 4> counts{};
  long truth_kicks = 0;
  long detected_kicks = 0;
  double absolute_kick_error = 0.0;  // sum over logs of |detected - truth|
  std::size_t logs = 0;

  [[nodiscard]] std::size_t total() const;
  [[nodiscard]] double accuracy() const;  // fraction of rows whose mode is right
  // Recall of one truth mode (NaN when it never occurs).
  [[nodiscard]] double recall(MotionMode truth) const;
  // Sum of |detected - truth| over logs divided by the truth total (0 without kicks).
  [[nodiscard]] double kick_count_error() const;
  void add(const ModeScore& other);
};

// One log: per-row truth and detected modes, and the kick totals.
[[nodiscard]] ModeScore score_modes(const std::vector<MotionMode>& truth,
                                    const std::vector<MotionMode>& detected, long truth_kicks,
                                    long detected_kicks);

// A confusion table in Markdown (rows = truth, columns = detected, row-normalised percent and
// counts), followed by accuracy and kick count error.
[[nodiscard]] std::string format_mode_score(const ModeScore& score);

}  // namespace divenav
