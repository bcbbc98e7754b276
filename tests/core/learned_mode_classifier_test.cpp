#include "modes/learned_mode_classifier.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>

#include "eval/mode_training.hpp"
#include "eval/simulated_mode_score.hpp"
#include "modes/mode_frame_features.hpp"
#include "sim/field_conditions.hpp"
#include "support/simulation_settings.hpp"
#include "support/test_paths.hpp"

namespace divenav {
namespace {

SimulationSettings dive(const std::string& family, const std::string& grade, std::uint64_t seed,
                        double duration_s) {
  SimulationSettings settings = test::simulation_settings("dive", grade, duration_s, 100.0, seed);
  apply_model_family(settings.scenario, family);
  return settings;
}

ModeTrainingSet tiny_training_set() {
  ModeTrainingSet set;
  for (const std::uint64_t seed : {1, 2})
    add_training_frames(dive("standard", "phone", seed, 900.0), 5, set);
  return set;
}

ModeScore score_learned(const SimulationSettings& settings, const LearnedModeClassifier& forest) {
  ModeScoring scoring;
  scoring.classifier = &forest;
  return score_simulated_modes(settings, scoring);
}

TEST(ModeFrameFeatures, OneRowOfNamedColumnsPerFrame) {
  const SimulatedModeLog run = simulate_mode_log(dive("standard", "phone", 1, 420.0));
  const ModeFeatures f = compute_mode_features(run.log);
  const std::vector<float> rows = mode_frame_features(f);
  const std::size_t width = mode_frame_feature_names().size();
  ASSERT_EQ(rows.size(), f.size() * width);
  // Column 0 is the activity itself; column 3 its maximum over the last 3 s, never below it.
  for (std::size_t k = 0; k < f.size(); k += 97) {
    EXPECT_FLOAT_EQ(rows[k * width], static_cast<float>(f.accel_activity_mps2[k])) << k;
    EXPECT_GE(rows[k * width + 3], rows[k * width]) << k;
  }
  EXPECT_TRUE(std::all_of(rows.begin(), rows.end(), [](float v) { return std::isfinite(v); }));
}

// Trained on two 15-minute standard dives, tested on a seed never trained on: well above what
// a forest trained on shuffled truth (the same frames, no relation to the features) reaches.
TEST(LearnedModeClassifier, TrainsDeterministicallyAndLearnsTheModes) {
  const ModeTrainingSet set = tiny_training_set();
  ASSERT_GT(set.size(), 2000u);
  ModeForestSettings settings;
  settings.trees = 12;
  const LearnedModeClassifier forest = LearnedModeClassifier::train(set, settings);
  EXPECT_EQ(forest.tree_count(), 12);
  const SimulationSettings held_out = dive("standard", "phone", 301, 900.0);
  const ModeScore score = score_learned(held_out, forest);
  EXPECT_GT(score.accuracy(), 0.95) << format_mode_score(score);
  EXPECT_LT(score.kick_count_error(), 0.03) << format_mode_score(score);

  const SimulatedModeLog run = simulate_mode_log(held_out);
  const ModeFeatures f = compute_mode_features(run.log);
  EXPECT_EQ(LearnedModeClassifier::train(set, settings).classify(f), forest.classify(f));

  ModeTrainingSet shuffled = set;
  std::shuffle(shuffled.labels.begin(), shuffled.labels.end(), std::mt19937(7));
  const ModeScore broken =
      score_learned(held_out, LearnedModeClassifier::train(shuffled, settings));
  EXPECT_LT(broken.accuracy(), 0.85) << format_mode_score(broken);
}

TEST(LearnedModeClassifier, SavedAndLoadedClassifiesAlike) {
  const LearnedModeClassifier forest =
      LearnedModeClassifier::train(tiny_training_set(), {8, 8, 20, 1.0, 1});
  const auto dir = test::scratch_dir("learned_mode_classifier");
  forest.save(dir / "forest.yml.gz");
  const LearnedModeClassifier loaded = LearnedModeClassifier::load(dir / "forest.yml.gz");
  EXPECT_EQ(loaded.tree_count(), 8);
  const SimulatedModeLog run = simulate_mode_log(dive("kick-glide", "phone", 302, 600.0));
  const ModeFeatures f = compute_mode_features(run.log);
  EXPECT_EQ(loaded.classify(f), forest.classify(f));
}

TEST(LearnedModeClassifier, UnreadableModelsAreErrorsNamingTheFile) {
  const auto dir = test::scratch_dir("learned_mode_classifier_bad");
  const auto expect_error = [](const std::filesystem::path& path, const std::string& words) {
    try {
      (void)LearnedModeClassifier::load(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path.string()), std::string::npos) << what;
      EXPECT_NE(what.find(words), std::string::npos) << what;
    }
  };
  expect_error(dir / "missing.yml", "cannot open");
  std::ofstream(dir / "garbage.yml") << "%YAML:1.0\n---\nnot_a_forest: [1, 2\n";
  expect_error(dir / "garbage.yml", "garbage.yml");
  std::ofstream(dir / "narrow.yml") << "%YAML:1.0\n---\ndivenav_feature_count: 3\n";
  expect_error(dir / "narrow.yml", "3 features");
  std::ofstream(dir / "empty_forest.yml")
      << "%YAML:1.0\n---\ndivenav_feature_count: " << mode_frame_feature_names().size()
      << "\ndivenav_vote_window_s: 1.\ndivenav_forest: {}\n";
  expect_error(dir / "empty_forest.yml", "forest");
}

// The shipped forest (resources/modes, scripts/train_mode_forest.sh: standard, kick-glide and
// drag, seeds 1-12) on families and seeds it was not trained on. The full held-out table is in
// docs/benchmarks.md; these bounds sit below its figures and above the rules' on the same dives.
TEST(LearnedModeClassifier, ShippedForestOnHeldOutFamilies) {
  const auto path = find_mode_model();
  ASSERT_TRUE(path) << "resources/modes/" << kModeForestFile
                    << " not found (scripts/train_mode_forest.sh writes it)";
  const LearnedModeClassifier forest = LearnedModeClassifier::load(*path);
  const ModeScore field = score_learned(dive("field", "phone", 311, 900.0), forest);
  EXPECT_GT(field.accuracy(), 0.97) << format_mode_score(field);
  const ModeScore bursts = score_learned(dive("kick-glide", "mems-good", 312, 900.0), forest);
  EXPECT_GT(bursts.accuracy(), 0.96) << format_mode_score(bursts);
  EXPECT_GT(bursts.recall(MotionMode::glide), 0.9) << format_mode_score(bursts);
}

}  // namespace
}  // namespace divenav
