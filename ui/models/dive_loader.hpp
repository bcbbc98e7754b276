#pragma once
// Turns what the user opens into a DiveData: a sensor log (processed by the pipeline), a
// track.csv (with its summary.json and a simulator truth.csv beside it, when present), a saved
// session, or the built-in demo dive (simulated, then processed). Runs on a worker thread:
// progress is reported through the callback and `cancel` is honoured between stages.
#include <atomic>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/dive_data.hpp"
#include "modes/mode_features.hpp"

namespace divenav::ui {

using LoadProgress = std::function<void(double fraction, const std::string& stage)>;

// By content, not by name: a JSON object with "divenav_session" is a session, a CSV whose
// header has east_m/north_m is a track, anything else is read as a sensor log.
[[nodiscard]] InputKind input_kind_of_text(std::string_view text);

// Thrown by load_input when the file holds several dives and none was picked: the window asks
// which one (one line per dive in `labels`) and loads again with its number.
class SeveralDives : public std::runtime_error {
 public:
  SeveralDives(const std::filesystem::path& path, std::vector<std::string> dive_labels);
  std::vector<std::string> labels;
};

// Any input DiveNav reads (docs/formats.md): a session, a track.csv, or through read_dive_file
// every log format (native and x-io CSV, phone loggers, Suunto JSON, FIT, Subsurface, UDDF,
// Seacraft). `dive_number` (1-based) picks one dive of a file that holds several; 0 means "ask":
// SeveralDives is thrown when there is more than one. InputError (file, line, column) for
// anything that cannot be read or processed; ProcessCancelled when cancelled.
[[nodiscard]] DiveData load_input(const std::filesystem::path& path,
                                  const ProcessSettings& settings,
                                  const LoadProgress& progress = {},
                                  const std::atomic<bool>* cancel = nullptr,
                                  std::size_t dive_number = 0);

// The demo's simulated log and truth (deterministic in the recipe), before processing.
struct DemoInputs {
  std::shared_ptr<const SensorLog> log;
  std::shared_ptr<const Track> truth;
  double declination_deg = 0.0;  // of the simulated site
};
[[nodiscard]] DemoInputs simulate_demo(const DemoRecipe& recipe);

// The simulated demo dive (seed 1 by default), processed like any log; its ground truth is kept.
[[nodiscard]] DiveData make_demo_dive(const DemoRecipe& recipe = {},
                                      const LoadProgress& progress = {},
                                      const std::atomic<bool>* cancel = nullptr);

// A processed log as DiveData (used by the loader and by sessions that reprocess).
[[nodiscard]] DiveData dive_from_log(std::shared_ptr<const SensorLog> log,
                                     const ProcessSettings& settings, const LoadProgress& progress,
                                     const std::atomic<bool>* cancel);

// Every attitude method's heading for a log (the pipeline's comparison run), e.g. to restore a
// session's comparison view; `absolute` says whether a magnetometer fixed north. The same run's
// filtered signals come with it.
struct LogHeadings {
  std::vector<MethodHeading> headings;
  bool absolute = true;
  std::vector<SignalSeries> filtered_signals;  // seed_signals of the run's mode features
};
[[nodiscard]] LogHeadings headings_of_log(const SensorLog& log, const ProcessSettings& settings,
                                          const std::atomic<bool>* cancel = nullptr);

// The orientation suite's method names ("gyro", "linear-kf", ...) as the view shows them.
[[nodiscard]] std::string method_label(const std::string& name);

// The seed's filtered signals (§3, Figures 4–7) from the pipeline's mode features (computed on
// the calibrated grid, ProcessResult::modes): each accelerometer axis and the magnitude
// band-passed 0.5–4 Hz, and the magnitude low-passed 0.5 Hz, zero phase, with the frames that
// depend on the filters' edge padding left out.
[[nodiscard]] std::vector<SignalSeries> seed_signals(const ModeFeatures& features);

// A simulator's truth.csv beside an input file (a simulated dive's folder), or null.
[[nodiscard]] std::shared_ptr<const Track> truth_beside(const std::filesystem::path& input);

// Everything derived from the track that the views share (fast ascents, headings, notes); the
// signals come from the pipeline's run (dive_from_log). Idempotent.
void complete_dive_data(DiveData& data);

}  // namespace divenav::ui
