#include "eval/mode_training.hpp"

#include <algorithm>

#include "eval/simulated_mode_score.hpp"
#include "modes/mode_frame_features.hpp"

namespace divenav {

std::size_t add_training_frames(const SimulationSettings& settings, std::size_t frame_stride,
                                ModeTrainingSet& set) {
  const SimulatedModeLog run = simulate_mode_log(settings);
  const ModeFeatures f = compute_mode_features(run.log, mode_settings_for(run.platform).features);
  if (f.size() == 0) return 0;
  const std::vector<float> rows = mode_frame_features(f);
  const std::size_t width = mode_frame_feature_names().size();
  const std::size_t stride = std::max<std::size_t>(1, frame_stride);
  std::size_t added = 0;
  for (std::size_t k = 0; k < f.size(); k += stride) {
    if (f.transient[k]) continue;  // the end-hold decides these, not the classifier
    const std::size_t end = k + 1 < f.size() ? f.first_imu[k + 1] : f.imu.size();
    const std::size_t middle = (f.first_imu[k] + end) / 2;
    set.labels.push_back(static_cast<int>(run.truth_per_row[f.imu.rows[middle]]));
    set.features.insert(set.features.end(), rows.begin() + static_cast<std::ptrdiff_t>(k * width),
                        rows.begin() + static_cast<std::ptrdiff_t>((k + 1) * width));
    ++added;
  }
  return added;
}

}  // namespace divenav
