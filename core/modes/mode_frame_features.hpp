#pragma once
// The learned classifier's inputs (learned_mode_classifier.hpp): one row per feature frame,
// built only from the rule detector's own features (mode_features.hpp), never from the raw log,
// so both detectors see the same signals. A frame alone cannot tell a coast from a stop or the
// edge of a kick burst from its middle, so each signal also enters through its context: centred
// means over 1 and 4 s and the maxima of the last and of the next 3 and 8 s (a glide follows
// kicking; a stop brakes within a second while a coast keeps decelerating for seconds). The 4 s
// activities also enter relative to their dive-wide 90th percentile (most of a dive is kicking):
// a slow kicker's smaller accelerations, unseen in training, then resemble a faster one's
// (docs/benchmarks.md: it helps on average, not on every dive).
#include <string>
#include <vector>

#include "modes/mode_features.hpp"

namespace divenav {

// The names of the columns, in order (the model file records their count).
[[nodiscard]] const std::vector<std::string>& mode_frame_feature_names();

// features.size() rows of mode_frame_feature_names().size() values, row-major.
[[nodiscard]] std::vector<float> mode_frame_features(const ModeFeatures& features);

}  // namespace divenav
