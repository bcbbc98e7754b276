// divenav evaluate-attitude LOG TRUTH: scores the orientation methods against a reference
// orientation file (BROAD's optical truth, the simulator's truth.csv) with the BROAD metrics.
// scripts/attitude_figures.sh runs it over the BROAD trials and simulated dives to regenerate
// docs/benchmarks-attitude.md.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "attitude_options.hpp"
#include "calib/navigation_calibration.hpp"
#include "command_registry.hpp"
#include "eval/attitude_evaluation.hpp"
#include "io/log_reader.hpp"
#include "pipeline/attitude_stage.hpp"

namespace divenav::cli {
namespace {

struct EvaluateAttitudeOptions {
  std::filesystem::path log;
  std::filesystem::path truth;
  std::string format = "text";
  bool no_header = false;
  bool calibrate = false;
  AttitudeOptions attitude;
};

void declare(CLI::App& app, EvaluateAttitudeOptions& o) {
  app.add_option("LOG", o.log, "the sensor log")->required()->type_name("FILE");
  app.add_option("TRUTH", o.truth,
                 "reference orientation (BROAD's optical truth or the simulator's truth.csv)")
      ->required()
      ->type_name("FILE");
  declare_attitude_options(app, o.attitude, true);
  app.add_option("--format", o.format, "table for reading, or CSV rows for scripts")
      ->check(CLI::IsMember({"text", "csv"}));
  app.add_flag("--no-header", o.no_header, "CSV rows without the header line");
  app.add_flag("--calibrate", o.calibrate,
               "apply the device calibration `divenav process` applies (gyro bias, accelerometer, "
               "magnetometer hard/soft iron from the log's rests and figure-eight) first");
}

void print_csv(const std::string& trial, const AttitudeEvaluation& evaluation, bool header) {
  if (header) {
    std::printf(
        "trial,method,total_deg,heading_deg,inclination_deg,samples,total_lag_shifted_deg,"
        "heading_offset_deg,sigma_coverage,mean_heading_sigma_deg,truth_lag_ms,magnetometer_lag_"
        "ms\n");
  }
  for (const MethodScore& s : evaluation.scores) {
    std::printf("%s,%s,%.3f,%.3f,%.3f,%zu,%.3f,%.3f,%.3f,%.3f,%.2f,%.2f\n", trial.c_str(),
                std::string(to_string(s.method)).c_str(), s.rmse.total_deg, s.rmse.heading_deg,
                s.rmse.inclination_deg, s.rmse.samples, s.rmse_lag_shifted.total_deg,
                s.heading_offset_deg, s.sigma_coverage, s.mean_heading_sigma_deg,
                evaluation.truth_lag.lag_s * 1e3, evaluation.magnetometer_lag_s * 1e3);
  }
}

void print_text(const std::string& trial, const AttitudeEvaluation& evaluation) {
  std::printf(
      "%s: the gyro lags the reference by %+.2f ms (%.2f rows, %zu rows matched); magnetometer "
      "lag compensated: %.2f ms\n",
      trial.c_str(), evaluation.truth_lag.lag_s * 1e3, evaluation.truth_lag.lag_rows,
      evaluation.truth_lag.samples, evaluation.magnetometer_lag_s * 1e3);
  std::printf("%-14s %9s %9s %9s %8s | %12s %11s %9s\n", "method", "total°", "heading°", "incl.°",
              "rows", "lag-shifted°", "offset°", "σ-cover");
  for (const MethodScore& s : evaluation.scores) {
    std::printf("%-14s %9.3f %9.3f %9.3f %8zu | %12.3f %11.3f %9.2f\n",
                std::string(to_string(s.method)).c_str(), s.rmse.total_deg, s.rmse.heading_deg,
                s.rmse.inclination_deg, s.rmse.samples, s.rmse_lag_shifted.total_deg,
                s.heading_offset_deg, s.sigma_coverage);
  }
}

int run_evaluate_attitude(const EvaluateAttitudeOptions& o) {
  const std::vector<AttitudeMethod> methods = attitude_methods_option(o.attitude, true);
  SensorLog log = read_sensor_log(o.log);
  std::optional<double> removed_bias_sigma_radps;
  if (o.calibrate) {
    // Score what `divenav process` would estimate: the same device calibration first.
    const NavigationCalibration calibration = calibrate_for_navigation(log);
    for (const std::string& note : calibration.calibration.report.notes)
      std::fprintf(stderr, "calibration: %s\n", note.c_str());
    if (calibration.mag_uncalibrated)
      std::fprintf(stderr, "calibration: magnetometer hard iron not estimated\n");
    log = calibrated_copy(log, calibration);
    removed_bias_sigma_radps = removed_gyro_bias_sigma_radps(calibration);
  }
  const OrientationTruth truth = read_orientation_truth(o.truth);
  AttitudeSettings settings = attitude_settings_options(o.attitude, log);
  settings.setup.removed_gyro_bias_sigma_radps = removed_bias_sigma_radps;
  const AttitudeEvaluation evaluation = evaluate_attitude(log, truth, methods, settings);
  std::string trial = o.log.filename().string();
  for (const char* suffix : {".gz", ".csv"}) {
    if (trial.size() > std::string(suffix).size() && trial.ends_with(suffix))
      trial.resize(trial.size() - std::string(suffix).size());
  }
  if (o.format == "csv") {
    print_csv(trial, evaluation, !o.no_header);
  } else {
    print_text(trial, evaluation);
  }
  return 0;
}

const CommandRegistration kRegistration{
    "evaluate-attitude",
    make_command("score the orientation methods against a reference orientation (BROAD metrics)",
                 declare, run_evaluate_attitude)};

}  // namespace
}  // namespace divenav::cli
