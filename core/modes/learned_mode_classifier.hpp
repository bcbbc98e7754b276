#pragma once
// A learned motion-mode classifier (issue 15): OpenCV's random forest (cv::ml::RTrees) on the
// frame features of mode_frame_features.hpp, trained on simulated dives whose truth is known
// (eval/mode_training.hpp, `divenav modes-train`), compared with the rules of mode_detector.hpp
// on held-out families and seeds (docs/benchmarks.md). The forest's votes are averaged over
// `vote_window_s` before the majority is taken, then the rule detector's end-hold and minimum
// durations apply (mode_detector.cpp), so the two differ only in how a frame is labelled.
// The shipped model is resources/modes/mode_forest.yml.gz (scripts/train_mode_forest.sh).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "modes/mode_features.hpp"
#include "modes/motion_mode.hpp"

namespace divenav {

inline constexpr const char* kModeForestFile = "mode_forest.yml.gz";

struct ModeForestSettings {
  int trees = 40;
  int max_depth = 12;
  int min_samples = 20;  // a node with fewer training frames is not split
  double vote_window_s = 1.0;
  int seed = 1;  // of OpenCV's generator, which draws each tree's bootstrap sample and splits
};

// Frames and their truth, one row of mode_frame_feature_names().size() values per frame.
struct ModeTrainingSet {
  std::vector<float> features;
  std::vector<int> labels;  // static_cast<int>(MotionMode)
  [[nodiscard]] std::size_t size() const { return labels.size(); }
};

class LearnedModeClassifier {
 public:
  // Deterministic: the same set and settings (seed included) give the same forest.
  [[nodiscard]] static LearnedModeClassifier train(const ModeTrainingSet& set,
                                                   const ModeForestSettings& settings = {});
  // Throws std::runtime_error naming the file when it cannot be read or is not a mode forest.
  [[nodiscard]] static LearnedModeClassifier load(const std::filesystem::path& path);
  void save(const std::filesystem::path& path) const;

  // One mode per feature frame (before minimum durations).
  [[nodiscard]] std::vector<MotionMode> classify(const ModeFeatures& features) const;
  [[nodiscard]] int tree_count() const;

 private:
  struct Forest;
  std::shared_ptr<const Forest> forest_;
  double vote_window_s_ = 1.0;
};

// Where the shipped forest is looked for: $DIVENAV_MODES_DIR, <prefix>/share/divenav/modes next
// to the installed executable, then the source tree's resources/modes.
[[nodiscard]] std::vector<std::filesystem::path> mode_model_search_path();
[[nodiscard]] std::optional<std::filesystem::path> find_mode_model();
// `given` when set, else the shipped forest; when there is none, throws std::runtime_error
// naming the folders searched, then `hint` (how the caller's user can give the file).
[[nodiscard]] std::filesystem::path mode_model_path(
    const std::optional<std::filesystem::path>& given, std::string_view hint);

}  // namespace divenav
