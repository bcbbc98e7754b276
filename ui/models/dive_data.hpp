#pragma once
// Everything the views show about one dive, as plain values (Qt-free, so a worker thread can
// build it). This is the one place where processing plugs into the window: the loader fills a
// DiveData, the document hands it to every view. What is not available for an input stays
// empty, and the views say so instead of drawing anything made up.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/sensor_log.hpp"
#include "models/view_state.hpp"
#include "pipeline/dive_summary.hpp"
#include "pipeline/process.hpp"
#include "track/ascent_rate.hpp"
#include "track/track.hpp"

namespace divenav::ui {

// Heading over time from one orientation method (raw gyro, compass, linear KF, EKF, smoother),
// from the pipeline's track, or the simulator's truth.
enum class HeadingRole { method, track, truth };
struct MethodHeading {
  std::string label;  // as the view shows it, e.g. "linear Kalman filter"
  HeadingRole role = HeadingRole::method;
  std::shared_ptr<const std::vector<double>> t_s;  // shared: six series of 720,000 samples
  std::vector<double> heading_deg;                 // [0, 360), NaN where the method has none
  std::vector<double> sigma_deg;                   // 1-sigma; empty when the method gives none
  bool reference = false;  // the pipeline's own method: the others are drawn against it
};

// One processed signal (e.g. a band-passed accelerometer axis), for the signals view.
enum class SignalGroup { axes, magnitude };
struct SignalSeries {
  std::string name;
  std::string unit;
  SignalGroup group = SignalGroup::axes;
  std::shared_ptr<const std::vector<double>> t_s;
  std::vector<double> value;
};

// dive_log: a dive computer's or scooter's file (depth profile, fixes, maybe the device's own
// route) with no IMU rows to dead-reckon.
enum class InputKind { none, demo, sensor_log, track_csv, session, dive_log };

// How a simulated demo dive was made, so a session can say (and redo) it.
struct DemoRecipe {
  std::string scenario = "dive";
  unsigned long seed = 1;
  std::string grade = "mems-good";
};

struct DiveData {
  InputKind kind = InputKind::none;
  std::string title;                  // shown in the window title
  std::filesystem::path source_path;  // what the user opened (log, track.csv or session)
  std::filesystem::path input_path;   // the input (log or track.csv) the results come from
  std::size_t dive_number = 1;        // which dive of a file that holds several (1-based)
  std::string input_format;           // e.g. "suunto-json", "fit" (read_dive_file's word)
  std::optional<DemoRecipe> demo;     // set for the built-in demo dive
  ProcessSettings settings;           // how the log was processed
  Track track;
  std::optional<DiveSummary> summary;    // the pipeline's figures (or summary.json's)
  bool summary_from_track_only = false;  // no pipeline summary: kicks, stride, current unknown
  std::shared_ptr<const SensorLog> log;  // raw sensor data; null when opened from a track.csv
  std::shared_ptr<const Track> truth;    // simulator ground truth, when known
  std::vector<MethodHeading> headings;   // per-method headings (+ track, truth)
  bool headings_absolute = true;         // false: no magnetometer, relative to the start
  std::vector<SignalSeries> filtered_signals;
  std::vector<FastAscent> fast_ascents;  // faster than 10 m/min
  std::vector<std::string> notes;        // what could not be shown, and why
  std::optional<ViewState> saved_view;   // from a session
  std::string plan_json;                 // the plan a session kept (divenav-plan JSON), or empty
};

}  // namespace divenav::ui
