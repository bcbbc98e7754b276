#include "modes/learned_mode_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <stdexcept>

#include "io/resource_path.hpp"
#include "modes/mode_frame_features.hpp"
#include "signal/moving_window.hpp"

namespace divenav {

struct LearnedModeClassifier::Forest {
  cv::Ptr<cv::ml::RTrees> trees;
};

namespace {

constexpr int kModes = 4;  // unknown, rest, kick, glide

int feature_count() {
  return static_cast<int>(mode_frame_feature_names().size());
}

cv::Mat as_samples(const std::vector<float>& features) {
  const int rows = static_cast<int>(features.size()) / feature_count();
  // OpenCV does not write through the samples; the const_cast only satisfies its constructor.
  return {rows, feature_count(), CV_32F, const_cast<float*>(features.data())};
}

}  // namespace

LearnedModeClassifier LearnedModeClassifier::train(const ModeTrainingSet& set,
                                                   const ModeForestSettings& settings) {
  if (set.size() == 0 || set.features.size() != set.size() * mode_frame_feature_names().size()) {
    throw std::invalid_argument("mode forest: no training frames, or rows of the wrong width");
  }
  cv::Mat responses(static_cast<int>(set.size()), 1, CV_32S, const_cast<int*>(set.labels.data()));
  cv::Mat var_type(1, feature_count() + 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  var_type.at<unsigned char>(feature_count()) = cv::ml::VAR_CATEGORICAL;
  const auto data =
      cv::ml::TrainData::create(as_samples(set.features), cv::ml::ROW_SAMPLE, responses,
                                cv::noArray(), cv::noArray(), cv::noArray(), var_type);
  auto trees = cv::ml::RTrees::create();
  trees->setMaxDepth(settings.max_depth);
  trees->setMinSampleCount(settings.min_samples);
  trees->setCVFolds(0);
  trees->setUseSurrogates(false);
  trees->setCalculateVarImportance(false);
  trees->setActiveVarCount(0);  // sqrt of the feature count at each split
  trees->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, settings.trees, 0.0));
  cv::setRNGSeed(settings.seed);  // RTrees draws from the calling thread's cv::theRNG()
  trees->train(data);
  LearnedModeClassifier out;
  out.forest_ = std::make_shared<const Forest>(Forest{trees});
  out.vote_window_s_ = settings.vote_window_s;
  return out;
}

LearnedModeClassifier LearnedModeClassifier::load(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw std::runtime_error(path.string() + ": cannot open the mode model (no such file)");
  }
  cv::FileStorage storage;
  try {
    storage.open(path.string(), cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path.string() + ": not a readable model file (" + e.msg + ")");
  }
  if (!storage.isOpened()) throw std::runtime_error(path.string() + ": cannot open the mode model");
  const int width = static_cast<int>(storage["divenav_feature_count"].real());
  if (width != feature_count()) {
    throw std::runtime_error(path.string() + ": a mode model for " + std::to_string(width) +
                             " features, this build computes " + std::to_string(feature_count()) +
                             " (retrain with scripts/train_mode_forest.sh)");
  }
  auto trees = cv::ml::RTrees::create();
  try {
    trees->read(storage["divenav_forest"]);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path.string() + ": not a mode forest (" + e.msg + ")");
  }
  if (!trees->isTrained() || !trees->isClassifier()) {
    throw std::runtime_error(path.string() + ": not a trained mode forest");
  }
  LearnedModeClassifier out;
  out.forest_ = std::make_shared<const Forest>(Forest{trees});
  out.vote_window_s_ = storage["divenav_vote_window_s"].real();
  return out;
}

void LearnedModeClassifier::save(const std::filesystem::path& path) const {
  cv::FileStorage storage(path.string(), cv::FileStorage::WRITE);
  if (!storage.isOpened()) throw std::runtime_error(path.string() + ": cannot write the model");
  storage << "divenav_feature_count" << feature_count();
  storage << "divenav_vote_window_s" << vote_window_s_;
  storage << "divenav_forest"
          << "{";
  forest_->trees->write(storage);
  storage << "}";
}

int LearnedModeClassifier::tree_count() const {
  return forest_ ? static_cast<int>(forest_->trees->getRoots().size()) : 0;
}

std::vector<MotionMode> LearnedModeClassifier::classify(const ModeFeatures& features) const {
  std::vector<MotionMode> out(features.size(), MotionMode::unknown);
  if (!forest_ || features.size() == 0) return out;
  const std::vector<float> rows = mode_frame_features(features);
  cv::Mat votes;
  forest_->trees->getVotes(as_samples(rows), votes, 0);
  // Row 0 holds the class of each column; then one row of vote counts per frame.
  const auto half = static_cast<std::size_t>(0.5 * vote_window_s_ * features.rate_hz);
  std::vector<std::vector<double>> smoothed;
  for (int c = 0; c < votes.cols; ++c) {
    std::vector<double> column(features.size());
    for (std::size_t i = 0; i < features.size(); ++i) {
      column[i] = votes.at<int>(static_cast<int>(i) + 1, c);
    }
    smoothed.push_back(moving_mean(column, half));
  }
  for (std::size_t i = 0; i < features.size(); ++i) {
    int best = 0;
    for (int c = 1; c < votes.cols; ++c) {
      if (smoothed[c][i] > smoothed[best][i]) best = c;
    }
    const int mode = votes.at<int>(0, best);
    if (mode >= 0 && mode < kModes) out[i] = static_cast<MotionMode>(mode);
  }
  return out;
}

std::vector<std::filesystem::path> mode_model_search_path() {
#ifdef DIVENAV_SOURCE_MODES_DIR
  return resource_search_path("DIVENAV_MODES_DIR", "modes", DIVENAV_SOURCE_MODES_DIR);
#else
  return resource_search_path("DIVENAV_MODES_DIR", "modes", nullptr);
#endif
}

std::optional<std::filesystem::path> find_mode_model() {
  for (const auto& dir : mode_model_search_path()) {
    std::error_code error;
    if (std::filesystem::is_regular_file(dir / kModeForestFile, error))
      return dir / kModeForestFile;
  }
  return std::nullopt;
}

std::filesystem::path mode_model_path(const std::optional<std::filesystem::path>& given,
                                      std::string_view hint) {
  if (given) return *given;
  if (auto found = find_mode_model()) return *found;
  std::string searched;
  for (const auto& dir : mode_model_search_path()) searched += " " + dir.string();
  throw std::runtime_error(std::string("learned modes: no ") + kModeForestFile + " in" + searched +
                           " (" + std::string(hint) + ")");
}

}  // namespace divenav
