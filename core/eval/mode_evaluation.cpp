#include "eval/mode_evaluation.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace divenav {
namespace {

constexpr std::array<MotionMode, 4> kModes = {MotionMode::unknown, MotionMode::rest,
                                              MotionMode::kick, MotionMode::glide};

std::size_t index_of(MotionMode mode) {
  return static_cast<std::size_t>(mode);
}

}  // namespace

std::size_t ModeScore::total() const {
  std::size_t sum = 0;
  for (const auto& row : counts) {
    for (const std::size_t c : row) sum += c;
  }
  return sum;
}

double ModeScore::accuracy() const {
  std::size_t right = 0;
  for (std::size_t m = 0; m < 4; ++m) right += counts[m][m];
  return total() ? static_cast<double>(right) / static_cast<double>(total()) : 0.0;
}

double ModeScore::recall(MotionMode truth) const {
  const auto& row = counts[index_of(truth)];
  std::size_t sum = 0;
  for (const std::size_t c : row) sum += c;
  if (sum == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(row[index_of(truth)]) / static_cast<double>(sum);
}

double ModeScore::kick_count_error() const {
  return truth_kicks > 0 ? absolute_kick_error / static_cast<double>(truth_kicks) : 0.0;
}

void ModeScore::add(const ModeScore& other) {
  for (std::size_t t = 0; t < 4; ++t) {
    for (std::size_t d = 0; d < 4; ++d) counts[t][d] += other.counts[t][d];
  }
  truth_kicks += other.truth_kicks;
  detected_kicks += other.detected_kicks;
  absolute_kick_error += other.absolute_kick_error;
  logs += other.logs;
}

ModeScore score_modes(const std::vector<MotionMode>& truth, const std::vector<MotionMode>& detected,
                      long truth_kicks, long detected_kicks) {
  if (truth.size() != detected.size()) {
    throw std::invalid_argument("score_modes: " + std::to_string(truth.size()) +
                                " truth rows but " + std::to_string(detected.size()) + " detected");
  }
  ModeScore score;
  for (std::size_t i = 0; i < truth.size(); ++i)
    ++score.counts[index_of(truth[i])][index_of(detected[i])];
  score.truth_kicks = truth_kicks;
  score.detected_kicks = detected_kicks;
  score.absolute_kick_error = static_cast<double>(std::labs(detected_kicks - truth_kicks));
  score.logs = 1;
  return score;
}

std::string format_mode_score(const ModeScore& score) {
  std::string out = "| truth \\ detected | unknown | rest | kick | glide | rows |\n";
  out += "|---|---|---|---|---|---|\n";
  char cell[96];
  for (const MotionMode t : kModes) {
    const auto& row = score.counts[index_of(t)];
    std::size_t sum = 0;
    for (const std::size_t c : row) sum += c;
    if (sum == 0) continue;
    out += "| ";
    out += to_string(t);
    out += " |";
    for (const MotionMode d : kModes) {
      std::snprintf(cell, sizeof cell, " %.1f%% |",
                    100.0 * static_cast<double>(row[index_of(d)]) / static_cast<double>(sum));
      out += cell;
    }
    std::snprintf(cell, sizeof cell, " %zu |\n", sum);
    out += cell;
  }
  std::snprintf(cell, sizeof cell, "\nsample accuracy: %.2f%% over %zu rows of %zu logs\n",
                100.0 * score.accuracy(), score.total(), score.logs);
  out += cell;
  std::snprintf(cell, sizeof cell,
                "kicks: truth %ld, detected %ld, count error %.2f%% (sum of |error| per log)\n",
                score.truth_kicks, score.detected_kicks, 100.0 * score.kick_count_error());
  out += cell;
  return out;
}

}  // namespace divenav
