#include "pipeline/process.hpp"

#include <future>
#include <optional>
#include <stdexcept>

#include "modes/learned_mode_classifier.hpp"
#include "pipeline/modes_stage.hpp"
#include "pipeline/sample_grid.hpp"
#include "pipeline/track_assembly.hpp"

namespace divenav {
namespace {

void report(const ProgressCallback& progress, const std::atomic<bool>* cancel, double fraction,
            const std::string& stage) {
  if (cancel && cancel->load()) throw ProcessCancelled();
  if (progress) progress(fraction, stage);
}

void take_notes(const StageNotes& notes, DiveSummary& summary) {
  summary.warnings.insert(summary.warnings.end(), notes.warnings.begin(), notes.warnings.end());
  summary.not_estimated.insert(summary.not_estimated.end(), notes.not_estimated.begin(),
                               notes.not_estimated.end());
}

// The learned mode classifier when asked for: the given forest or the shipped one; an error
// naming the places searched when there is none.
std::optional<LearnedModeClassifier> load_learned_modes(const ProcessSettings& settings,
                                                        DiveSummary& summary) {
  if (!settings.learned_modes) return std::nullopt;
  const std::filesystem::path path = mode_model_path(
      settings.modes_model.empty() ? std::nullopt
                                   : std::optional<std::filesystem::path>(settings.modes_model),
      "set DIVENAV_MODES_DIR");
  summary.modes_classifier = "learned: " + path.string();
  return LearnedModeClassifier::load(path);
}

// Gyro bias, accelerometer bias/scale and magnetometer hard/soft iron from the log itself
// (rests, the surface figure-eight); what the data cannot support is reported, not guessed.
void note_calibration(const NavigationCalibration& calibration, DiveSummary& summary) {
  for (const auto& note : calibration.calibration.report.notes) {
    summary.warnings.push_back("calibration: " + note);
  }
  if (calibration.mag_uncalibrated) {
    summary.warnings.push_back(
        "magnetometer not calibrated (no usable calibration motion): headings may be biased by "
        "tens of degrees; the ellipses allow for it");
  }
}

void summarise_position(const PositionStageResult& position, DiveSummary& summary) {
  if (position.diver) {
    const DeadReckoningResult& dr = *position.diver;
    summary.stride_m = dr.stride_m;
    summary.stride_sigma_m = dr.stride_sigma_m;
    summary.stride_start_m = Eigen::Vector2d(dr.stride_start.value_m, dr.stride_start.sigma_m);
    summary.stride_end_m = Eigen::Vector2d(dr.stride_end.value_m, dr.stride_end.sigma_m);
    summary.stride_prior_m = Eigen::Vector2d(dr.stride_prior.value_m, dr.stride_prior.sigma_m);
    summary.current_en_mps = dr.current_en_mps;
    summary.current_sigma_en_mps = dr.current_cov.diagonal().cwiseSqrt();
    summary.heading_bias_deg = dr.heading_bias_deg;
    summary.heading_bias_sigma_deg = dr.heading_bias_sigma_deg;
    if (dr.mount_yaw_prior_sigma_deg > 0.0) {
      summary.mount_yaw_deg = dr.mount_yaw_deg;
      summary.mount_yaw_sigma_deg = dr.mount_yaw_sigma_deg;
      summary.mount_yaw_from_kicks_deg = dr.mount_yaw_prior_deg;
      summary.mount_yaw_from_kicks_sigma_deg = dr.mount_yaw_prior_sigma_deg;
    }
  }
  if (position.foot) summary.kicks = position.foot->stance_phases;
}

}  // namespace

ProcessResult process_log(const SensorLog& log, const ProcessSettings& settings,
                          const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  ProcessResult r;
  r.summary.source = log.source;
  r.summary.platform = to_string(settings.platform);
  r.summary.warnings = log.warnings;
  report(progress, cancel, 0.0, "calibration");
  r.calibration = calibrate_for_navigation(log);
  note_calibration(r.calibration, r.summary);
  report(progress, cancel, 0.1, "reading rows");
  SampleGrid grid = make_sample_grid(log, r.calibration.calibration);
  r.site = locate_site(log, settings.extra_fixes, settings.declination_deg);
  take_notes(r.site.notes, r.summary);
  r.summary.declination_deg = r.site.declination.declination_deg;
  r.summary.declination_source = r.site.declination.source;
  r.summary.declination_detail = r.site.declination.detail;
  report(progress, cancel, 0.1, "depth");
  DepthSettings depth;
  depth.water = settings.water;
  depth.surface_pressure_hpa = settings.surface_pressure_hpa;
  depth.gravity_mps2 = r.site.gravity_mps2;
  r.depth = estimate_depth(grid.samples, depth);
  take_notes({r.depth.warnings, r.depth.not_estimated}, r.summary);
  if (!r.depth.depth_m.empty() && !r.depth.from_depth_column) {
    r.summary.depth_sigma_m = r.depth.depth_sigma_m;
  }
  report(progress, cancel, 0.2, "attitude and motion modes");
  // The modes read only the grid, so they run on the second core beside the attitude (0.2 s of
  // a 2-hour dive's 0.6 s for the two); notes are taken in the same order as before.
  StageNotes mode_notes;
  // Loaded here, not on the worker: a missing or foreign forest file is the caller's error.
  const std::optional<LearnedModeClassifier> learned = load_learned_modes(settings, r.summary);
  auto modes = std::async(std::launch::async, [&grid, &settings, &mode_notes, &learned] {
    return detect_grid_modes(grid, settings.platform, mode_notes, learned ? &*learned : nullptr);
  });
  r.attitude = estimate_grid_attitude(grid, r.calibration, settings, r.site.declination);
  r.modes = modes.get();
  take_notes(r.attitude.notes, r.summary);
  r.headings = r.attitude.comparison;
  take_notes(mode_notes, r.summary);
  r.summary.kicks = r.modes.kicks.size();
  report(progress, cancel, 0.6, "position");
  r.position = estimate_grid_position(grid, r.site, r.depth, r.attitude, r.modes, settings);
  take_notes(r.position.notes, r.summary);
  summarise_position(r.position, r.summary);
  report(progress, cancel, 0.95, "summary");
  // The track takes the per-row series out of the grid and the stage results (one owner).
  r.track = assemble_track(grid, r.site, r.depth, r.attitude, r.modes, r.position);
  summarise_track(r.track, r.summary);
  report(progress, cancel, 1.0, "done");
  return r;
}

}  // namespace divenav
