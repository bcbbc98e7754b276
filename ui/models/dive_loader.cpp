#include "models/dive_loader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "attitude/attitude_estimation.hpp"
#include "formats/dive_file_reader.hpp"
#include "formats/utc_time.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "io/log_reader.hpp"
#include "math/rotation.hpp"
#include "models/dive_record_track.hpp"
#include "models/session_file.hpp"
#include "modes/mode_features.hpp"
#include "pipeline/summary_reader.hpp"
#include "sim/simulator.hpp"
#include "sim/truth_io.hpp"
#include "track/track_io.hpp"

namespace divenav::ui {

namespace {

// Where the pipeline's progress goes in the whole load (reading the file comes first).
constexpr double kReadShare = 0.15;

void report(const LoadProgress& progress, double fraction, const std::string& stage) {
  if (progress) progress(std::clamp(fraction, 0.0, 1.0), stage);
}

void check_cancel(const std::atomic<bool>* cancel) {
  if (cancel && cancel->load()) throw ProcessCancelled();
}

std::string first_line(std::string_view text) {
  std::size_t start = 0;
  // Skip `# ...` metadata lines: the header line is what tells a track from a log.
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string_view line =
        text.substr(start, end == std::string_view::npos ? text.npos : end - start);
    if (!line.empty() && line.front() != '#') return std::string(line);
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return {};
}

std::shared_ptr<const Track> truth_as_track(const SimulatedTruth& truth) {
  auto track = std::make_shared<Track>();
  track->resize(truth.states.size());
  for (std::size_t i = 0; i < truth.states.size(); ++i) {
    const TruthState& s = truth.states[i];
    track->t_s[i] = s.t_s;
    track->position_enu_m[i] = s.position_enu_m;
    track->depth_m[i] = -s.position_enu_m.z();
    track->device_to_enu[i] = s.device_to_enu;
    track->heading_deg[i] = heading_deg(s.device_to_enu);
    track->mode[i] = s.mode;
    track->speed_mps[i] = s.velocity_enu_mps.head<2>().norm();
  }
  track->origin = truth.origin;
  return track;
}

std::string file_title(const std::filesystem::path& path) {
  const std::string parent = path.parent_path().filename().string();
  return parent.empty() ? path.filename().string() : parent + "/" + path.filename().string();
}

DiveData track_from_text(const std::filesystem::path& path, const std::string& text) {
  DiveData data;
  data.kind = InputKind::track_csv;
  data.source_path = path;
  data.input_path = std::filesystem::absolute(path);
  data.title = file_title(path);
  data.track = parse_track_csv(text, path.string());
  const std::filesystem::path summary_path = path.parent_path() / "summary.json";
  if (std::filesystem::exists(summary_path)) {
    DiveSummary summary = read_summary_json(summary_path);
    // Only a summary of this very track: same duration (a stale one would mislead).
    const double duration_s =
        data.track.size() ? data.track.t_s.back() - data.track.t_s.front() : 0;
    if (std::fabs(summary.duration_s - duration_s) < 0.5) {
      data.summary = std::move(summary);
    } else {
      data.notes.push_back(summary_path.string() + " does not match this track (duration " +
                           std::to_string(summary.duration_s) + " s): not used");
    }
  }
  data.truth = truth_beside(path);
  return data;
}

}  // namespace

std::vector<SignalSeries> seed_signals(const ModeFeatures& f) {
  if (f.size() == 0) return {};
  const auto masked = [&](auto value_of) {
    std::vector<double> out(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) {
      // Frames whose filter output depends on the edge padding are not shown.
      out[k] = f.transient[k] ? std::numeric_limits<double>::quiet_NaN() : value_of(k);
    }
    return out;
  };
  const auto t_s = std::make_shared<const std::vector<double>>(f.t_s);
  const char* axis[] = {"x", "y", "z"};
  std::vector<SignalSeries> out;
  for (int a = 0; a < 3; ++a) {
    out.push_back({std::string("a") + axis[a] + " band-passed 0.5–4 Hz", "m/s²", SignalGroup::axes,
                   t_s, masked([&](std::size_t k) { return f.band_accel_mps2[k][a]; })});
  }
  out.push_back({"|a| band-passed 0.5–4 Hz", "m/s²", SignalGroup::magnitude, t_s,
                 masked([&](std::size_t k) { return f.band_magnitude_mps2[k]; })});
  out.push_back({"|a| low-passed 0.5 Hz", "m/s²", SignalGroup::magnitude, t_s,
                 masked([&](std::size_t k) { return f.smooth_magnitude_mps2[k]; })});
  return out;
}

std::shared_ptr<const Track> truth_beside(const std::filesystem::path& input) {
  const std::filesystem::path candidate = input.parent_path() / "truth.csv";
  if (!std::filesystem::exists(candidate)) return nullptr;
  return std::make_shared<const Track>(read_truth_csv(candidate).track);
}

InputKind input_kind_of_text(std::string_view text) {
  const auto start = text.find_first_not_of(" \t\r\n");
  if (start != std::string_view::npos && text[start] == '{') {
    return text.substr(0, 4096).find("\"divenav_session\"") != std::string_view::npos
               ? InputKind::session
               : InputKind::none;
  }
  const std::string header = first_line(text);
  if (header.find("east_m") != std::string::npos && header.find("north_m") != std::string::npos) {
    return InputKind::track_csv;
  }
  return InputKind::sensor_log;
}

std::vector<MethodHeading> method_headings(const HeadingComparison& comparison) {
  const auto t_s = std::make_shared<const std::vector<double>>(comparison.t_s);
  std::vector<MethodHeading> out;
  for (const divenav::HeadingSeries& series : comparison.series) {
    out.push_back({method_label(series.name), HeadingRole::method, t_s, series.heading_deg,
                   series.sigma_deg, series.reference});
  }
  return out;
}

DiveData dive_from_log(std::shared_ptr<const SensorLog> log, const ProcessSettings& settings,
                       const LoadProgress& progress, const std::atomic<bool>* cancel) {
  DiveData data;
  data.kind = InputKind::sensor_log;
  data.settings = settings;
  const auto pipeline_progress = [&](double fraction, const std::string& stage) {
    report(progress, kReadShare + (1.0 - kReadShare) * 0.9 * fraction, stage);
  };
  ProcessSettings with_comparison = settings;
  with_comparison.compare_headings = true;  // every attitude method, for the comparison view
  ProcessResult result = process_log(*log, with_comparison, pipeline_progress, cancel);
  data.track = std::move(result.track);
  data.summary = std::move(result.summary);
  if (result.headings) {
    data.headings = method_headings(*result.headings);
    data.headings_absolute = result.headings->absolute_heading;
  }
  data.filtered_signals = seed_signals(result.modes.features);
  data.log = std::move(log);
  return data;
}

LogHeadings headings_of_log(const SensorLog& log, const ProcessSettings& settings,
                            const std::atomic<bool>* cancel) {
  ProcessSettings with_comparison = settings;
  with_comparison.compare_headings = true;
  const ProcessResult result = process_log(log, with_comparison, {}, cancel);
  if (!result.headings) return {};
  return {method_headings(*result.headings), result.headings->absolute_heading,
          seed_signals(result.modes.features)};
}

std::string method_label(const std::string& name) {
  if (name == "gyro") return "raw gyro integration";
  if (name == "compass") return "compass";
  if (name == "complementary") return "complementary filter";
  if (name == "linear-kf") return "linear Kalman filter";
  if (name == "ekf") return "EKF";
  if (name == "smoother") return "smoother (EKF + RTS)";
  return name;
}

SeveralDives::SeveralDives(const std::filesystem::path& path, std::vector<std::string> dive_labels)
    : std::runtime_error(path.string() + " holds " + std::to_string(dive_labels.size()) +
                         " dives: pick one"),
      labels(std::move(dive_labels)) {}

namespace {

// A file read by read_dive_file: its IMU recording processed, or one of its dives shown as the
// device recorded it (its own route, or the depth profile alone).
DiveData dive_file_input(const std::filesystem::path& path, const ProcessSettings& settings,
                         const LoadProgress& progress, const std::atomic<bool>* cancel,
                         std::size_t dive_number) {
  DiveFile file = read_dive_file(path);
  check_cancel(cancel);
  if (!file.imu && file.dives.size() > 1 && dive_number == 0) {
    std::vector<std::string> labels;
    for (std::size_t k = 0; k < file.dives.size(); ++k)
      labels.push_back(dive_label(file.dives[k], k + 1));
    throw SeveralDives(path, std::move(labels));
  }
  const std::size_t number = std::max<std::size_t>(dive_number, 1);
  DiveData data;
  const std::string format = file.format;
  std::vector<std::string> warnings = file.warnings;
  if (file.imu) {
    auto log = std::make_shared<SensorLog>(sensor_log_of(std::move(file), number));
    report(progress, kReadShare, "processing");
    data = dive_from_log(std::move(log), settings, progress, cancel);
  } else {
    const DiveRecord& dive = pick_dive(file, number);
    data.kind = InputKind::dive_log;
    data.settings = settings;
    data.track = dive_record_track(dive, data.notes);
  }
  data.source_path = path;
  data.input_path = std::filesystem::absolute(path);
  data.dive_number = number;
  data.input_format = format;
  data.title = file_title(path) + (number > 1 ? " (dive " + std::to_string(number) + ")" : "");
  data.truth = truth_beside(path);
  for (std::string& warning : warnings) data.notes.push_back(std::move(warning));
  return data;
}

}  // namespace

DiveData load_input(const std::filesystem::path& path, const ProcessSettings& settings,
                    const LoadProgress& progress, const std::atomic<bool>* cancel,
                    std::size_t dive_number) {
  report(progress, 0.0, "reading " + path.filename().string());
  DiveData data;
  // Sessions and tracks are DiveNav's own files; everything else is found by read_dive_file.
  const std::string text =
      std::filesystem::is_regular_file(path) ? read_file_text(path) : std::string();
  check_cancel(cancel);
  switch (text.empty() ? InputKind::none : input_kind_of_text(text)) {
    case InputKind::session:
      data = read_session_text(text, path, progress, cancel);
      break;
    case InputKind::track_csv:
      data = track_from_text(path, text);
      break;
    default:
      data = dive_file_input(path, settings, progress, cancel, dive_number);
      break;
  }
  check_cancel(cancel);
  report(progress, 0.97, "preparing views");
  complete_dive_data(data);
  report(progress, 1.0, "done");
  return data;
}

DemoInputs simulate_demo(const DemoRecipe& recipe) {
  SimulationSettings simulation_settings;
  simulation_settings.scenario.name = recipe.scenario;
  simulation_settings.scenario.seed = recipe.seed;
  simulation_settings.grade = recipe.grade;
  const Simulation simulation = simulate(simulation_settings);
  auto log = std::make_shared<SensorLog>(simulation.log);
  log->source = "demo dive (simulated: " + recipe.scenario + ", seed " +
                std::to_string(recipe.seed) + ", " + recipe.grade + ")";
  return {std::move(log), truth_as_track(simulation.truth),
          simulation_settings.field.declination_deg};
}

DiveData make_demo_dive(const DemoRecipe& recipe, const LoadProgress& progress,
                        const std::atomic<bool>* cancel) {
  report(progress, 0.0, "simulating the demo dive");
  DemoInputs inputs = simulate_demo(recipe);
  check_cancel(cancel);
  ProcessSettings settings;
  // A diver knows the site's declination (charts give it); the simulated field has it.
  settings.declination_deg = inputs.declination_deg;
  report(progress, kReadShare, "processing");
  DiveData data = dive_from_log(std::move(inputs.log), settings, progress, cancel);
  data.kind = InputKind::demo;
  data.demo = recipe;
  data.title = "Demo dive (simulated, seed " + std::to_string(recipe.seed) + ")";
  data.truth = std::move(inputs.truth);
  report(progress, 0.97, "preparing views");
  complete_dive_data(data);
  report(progress, 1.0, "done");
  return data;
}

void complete_dive_data(DiveData& data) {
  const Track& track = data.track;
  if (!data.summary) {
    DiveSummary summary;
    summary.source = data.source_path.string();
    summarise_track(track, summary);
    data.summary = std::move(summary);
    data.summary_from_track_only = true;
  }
  data.fast_ascents = find_fast_ascents(track.t_s, track.depth_m);
  // The track's own heading stands in when the per-method comparison is not available.
  const bool has_methods =
      std::any_of(data.headings.begin(), data.headings.end(),
                  [](const MethodHeading& h) { return h.role == HeadingRole::method; });
  std::erase_if(data.headings,
                [](const MethodHeading& h) { return h.role != HeadingRole::method; });
  if (!has_methods && track.size()) {
    data.headings.push_back({"DiveNav track", HeadingRole::track,
                             std::make_shared<const std::vector<double>>(track.t_s),
                             track.heading_deg, track.heading_sigma_deg});
  }
  if (data.truth) {
    data.headings.push_back({"truth (simulator)",
                             HeadingRole::truth,
                             std::make_shared<const std::vector<double>>(data.truth->t_s),
                             data.truth->heading_deg,
                             {}});
  }
}

}  // namespace divenav::ui
