// divenav modes-train: trains the learned motion-mode classifier (core/modes/
// learned_mode_classifier) on simulated dives of the given families, grades and seeds, and writes
// it as an OpenCV model file. scripts/train_mode_forest.sh holds the recipe of the shipped model.
#include <fmt/format.h>

#include <iostream>
#include <sstream>

#include "command_registry.hpp"
#include "eval/mode_training.hpp"
#include "seed_range.hpp"
#include "sim/field_conditions.hpp"
#include "sim/scenario.hpp"
#include "sim/sensor_grade.hpp"

namespace divenav::cli {
namespace {

struct ModesTrainOptions {
  std::vector<std::string> families{"standard", "kick-glide", "drag"};
  std::vector<std::string> grades{"phone", "mems-good"};
  std::string seeds = "1-12";
  double duration_s = 0.0;
  std::size_t frame_stride = 10;
  ModeForestSettings forest;
  std::string out;
};

void declare(CLI::App& app, ModesTrainOptions& o) {
  app.add_option("--families", o.families, "dive model families to train on (docs/simulator.md)")
      ->delimiter(',')
      ->check(CLI::IsMember(model_family_names()))
      ->capture_default_str();
  app.add_option("--grades", o.grades, "simulated sensor grades")
      ->delimiter(',')
      ->check(CLI::IsMember(sensor_grade_names()))
      ->capture_default_str();
  app.add_option("--seeds", o.seeds, "simulation seeds, FIRST-LAST or one seed")
      ->type_name("FIRST-LAST")
      ->capture_default_str();
  app.add_option("--duration", o.duration_s, "simulated seconds (0 = the dive's own)")
      ->type_name("S")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--frame-stride", o.frame_stride, "keep every N-th 20 Hz feature frame")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--trees", o.forest.trees, "trees in the forest")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--depth", o.forest.max_depth, "maximum tree depth")
      ->check(CLI::Range(1, 30))
      ->capture_default_str();
  app.add_option("--min-samples", o.forest.min_samples, "fewest frames in a node that is split")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--vote-window", o.forest.vote_window_s, "seconds over which votes are averaged")
      ->type_name("S")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--seed", o.forest.seed, "seed of the forest's random draws")
      ->capture_default_str();
  app.add_option("--out", o.out, "model file to write (.yml or .yml.gz)")->required();
}

int run_modes_train(const ModesTrainOptions& o) {
  const SeedRange seeds = parse_seed_range(o.seeds);
  ModeTrainingSet set;
  for (const std::string& family : o.families) {
    for (const std::string& grade : o.grades) {
      for (std::uint64_t seed = seeds.first; seed <= seeds.last; ++seed) {
        SimulationSettings settings;
        settings.scenario.name = "dive";
        settings.scenario.seed = seed;
        settings.scenario.duration_s = o.duration_s;
        settings.grade = grade;
        apply_model_family(settings.scenario, family);
        add_training_frames(settings, o.frame_stride, set);
      }
    }
  }
  std::array<std::size_t, 4> per_mode{};
  for (const int label : set.labels) ++per_mode[static_cast<std::size_t>(label)];
  std::cout << fmt::format(
      "{} training frames (unknown {}, rest {}, kick {}, glide {}) from {} runs\n", set.size(),
      per_mode[0], per_mode[1], per_mode[2], per_mode[3],
      o.families.size() * o.grades.size() * (seeds.last - seeds.first + 1));
  const LearnedModeClassifier forest = LearnedModeClassifier::train(set, o.forest);
  forest.save(o.out);
  std::cout << fmt::format("{} trees written to {}\n", forest.tree_count(), o.out);
  return 0;
}

const CommandRegistration kRegistration{
    "modes-train", make_command("train the learned motion-mode classifier on simulated dives",
                                declare, run_modes_train)};

}  // namespace
}  // namespace divenav::cli
