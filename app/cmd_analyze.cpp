// divenav analyze LOG --out DIR: the seed's signals (ESGI 85 §3, Figures 4-7) as CSV for
// plotting — band-passed accelerometer axes, magnitude, smoothed magnitude, magnetometer
// heading — with the motion modes and kick cycles, and the filters' delay and settle time.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "calib/device_calibration.hpp"
#include "calib/device_profile.hpp"
#include "command_registry.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "io/log_reader.hpp"
#include "io/number_format.hpp"
#include "modes/mode_detector.hpp"
#include "signal/mag_heading.hpp"

namespace divenav::cli {
namespace {

struct AnalyzeOptions {
  std::filesystem::path log;
  std::filesystem::path out;
  std::string platform = "diver";
  std::optional<std::string> profile;
  bool no_calibration = false;
  bool causal = false;
  double declination_deg = 0.0;
};

void declare(CLI::App& app, AnalyzeOptions& o) {
  app.add_option("LOG", o.log, "the sensor log to analyse")->required()->type_name("FILE");
  app.add_option("--out", o.out, "folder for signals.csv, kicks.csv and analysis.json")
      ->required()
      ->type_name("DIR");
  app.add_option("--platform", o.platform, "mode detector settings for this carrier")
      ->check(CLI::IsMember({"diver", "vehicle", "foot"}));
  auto* profile = app.add_option("--profile", o.profile,
                                 "apply this saved device profile (from divenav calibrate) "
                                 "instead of calibrating from the log")
                      ->type_name("PROFILE.json");
  app.add_flag("--no-calibration", o.no_calibration, "analyse the raw readings")->excludes(profile);
  app.add_flag("--causal", o.causal,
               "apply the filters forward only, as in real time (default: zero-phase)");
  app.add_option("--declination", o.declination_deg,
                 "magnetic declination in degrees, east positive, for heading_deg")
      ->type_name("DEG");
  app.footer(
      "Writes DIR/signals.csv (band-passed axes, magnitude, smoothed magnitude, heading, mode),\n"
      "DIR/kicks.csv and DIR/analysis.json (filters, delay, settle time, mode durations).");
}

// Mean magnetometer reading of each feature frame (NaN where none sampled).
std::vector<Eigen::Vector3d> frame_mag(const SensorLog& log, const ModeFeatures& f) {
  std::vector<Eigen::Vector3d> out(f.size(), Eigen::Vector3d::Constant(std::nan("")));
  if (!log.has_mag()) return out;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const std::size_t first_row = f.imu.rows[f.first_imu[k]];
    const std::size_t end_row = k + 1 < f.size() ? f.imu.rows[f.first_imu[k + 1]] : log.size();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (std::size_t row = first_row; row < end_row; ++row) {
      if (is_missing(log.mag_uT[row])) continue;
      sum += log.mag_uT[row];
      ++count;
    }
    if (count > 0) out[k] = sum / count;
  }
  return out;
}

std::string signals_csv(const SensorLog& log, const ModeFeatures& f,
                        const std::vector<MotionMode>& modes, double declination_deg) {
  std::string out =
      "t_s,ax_band_mps2,ay_band_mps2,az_band_mps2,magnitude_mps2,magnitude_band_mps2,"
      "magnitude_smooth_mps2,heading_deg,mode,settled,forward_accel_mps2\n";
  const std::vector<Eigen::Vector3d> mag = frame_mag(log, f);
  const double nan = std::nan("");
  for (std::size_t k = 0; k < f.size(); ++k) {
    const bool settled = f.transient[k] == 0;  // edge frames: filtered cells left empty
    append_fixed(out, f.t_s[k], 4);
    for (const double v :
         {f.band_accel_mps2[k].x(), f.band_accel_mps2[k].y(), f.band_accel_mps2[k].z()}) {
      out += ',';
      append_number(out, settled ? v : nan, 6);
    }
    out += ',';
    append_number(out, f.magnitude_mps2[k], 7);
    out += ',';
    append_number(out, settled ? f.band_magnitude_mps2[k] : nan, 6);
    out += ',';
    append_number(out, settled ? f.smooth_magnitude_mps2[k] : nan, 7);
    out += ',';
    append_fixed(out, magnetic_heading_deg(f.gravity_dir[k], mag[k], declination_deg), 2);
    out += ',';
    out += to_string(modes[k]);
    out += settled ? ",1," : ",0,";
    append_number(out, f.forward_accel_mps2[k], 6);  // the glide rule's deceleration
    out += '\n';
  }
  return out;
}

std::string kicks_csv(const std::vector<KickCycle>& kicks) {
  std::string out = "t_s,period_s,cadence_hz,amplitude_mps2\n";
  for (const KickCycle& k : kicks) {
    append_fixed(out, k.t_s, 4);
    for (const double v : {k.period_s, k.cadence_hz, k.amplitude_mps2}) {
      out += ',';
      append_number(out, v, 6);
    }
    out += '\n';
  }
  return out;
}

nlohmann::json filter_json(const FirSpec& spec, bool causal) {
  const FirDesign design = design_fir1(spec);
  return {{"band", to_string(spec.band)},
          {"order", design.order()},
          {"taps", design.coefficients.size()},
          {"low_hz", spec.low_hz},
          {"high_hz", spec.band == FirBand::bandpass ? spec.high_hz : 0.0},
          {"rate_hz", spec.rate_hz},
          {"application", causal ? "causal" : "zero-phase (forward-backward)"},
          {"group_delay_s", causal ? design.group_delay_s() : 0.0},
          {"settle_time_s", design.settle_time_s()}};
}

nlohmann::json analysis_json(const ModeDetection& d, const ModeFeatures& shown,
                             const std::vector<std::string>& notes) {
  nlohmann::json seconds;
  const double frame_s = 1.0 / shown.rate_hz;
  for (const MotionMode m :
       {MotionMode::rest, MotionMode::kick, MotionMode::glide, MotionMode::unknown}) {
    seconds[std::string(to_string(m))] =
        frame_s *
        static_cast<double>(std::count(d.mode_per_frame.begin(), d.mode_per_frame.end(), m));
  }
  double cadence = 0.0;
  for (const KickCycle& k : d.kicks) cadence += k.cadence_hz;
  return {
      {"frame_rate_hz", shown.rate_hz},
      {"frames", shown.size()},
      {"band_filter", filter_json(shown.band_spec, shown.causal)},
      {"smooth_filter", filter_json(shown.smooth_spec, shown.causal)},
      {"mode_seconds", seconds},
      {"kick_cycles", d.kicks.size()},
      {"mean_cadence_hz", d.kicks.empty() ? 0.0 : cadence / static_cast<double>(d.kicks.size())},
      {"calibration", notes}};
}

// The calibration applied before analysis: a saved profile, this log's own, or none.
std::vector<std::string> calibrate(SensorLog& log, const AnalyzeOptions& o) {
  if (const auto& profile = o.profile) {
    apply_calibration(log, load_device_profile(*profile));
    return {"applied device profile " + *profile};
  }
  if (o.no_calibration) return {"not calibrated (--no-calibration)"};
  CalibrationSettings settings;
  settings.measure_noise = false;
  const DeviceCalibration calibration = calibrate_device(log, settings);
  apply_calibration(log, calibration);
  std::vector<std::string> notes{"calibrated from this log: " + *log.meta("calibration")};
  notes.insert(notes.end(), calibration.report.notes.begin(), calibration.report.notes.end());
  return notes;
}

int run_analyze(const AnalyzeOptions& o) {
  SensorLog log = read_sensor_log(o.log);
  const std::vector<std::string> notes = calibrate(log, o);
  const ModeSettings settings = mode_settings_for(platform_from_string(o.platform));
  const ModeDetection detection = detect_motion_modes(log, settings);
  ModeFeatureSettings shown_settings = settings.features;
  shown_settings.causal = o.causal;
  const ModeFeatures shown =
      shown_settings.causal ? compute_mode_features(log, shown_settings) : detection.features;
  if (shown.size() == 0) {
    throw InputError(log.source, 0, 0, "analyze: too few IMU samples for the seed's filters");
  }
  const std::filesystem::path& dir = o.out;
  std::filesystem::create_directories(dir);
  write_file_text(dir / "signals.csv",
                  signals_csv(log, shown, detection.mode_per_frame, o.declination_deg));
  write_file_text(dir / "kicks.csv", kicks_csv(detection.kicks));
  const nlohmann::json summary = analysis_json(detection, shown, notes);
  write_file_text(dir / "analysis.json", summary.dump(2) + "\n");
  const nlohmann::json& band = summary["band_filter"];
  std::cout << fmt::format("analysed {}: {} frames at {:g} Hz, {} kick cycles\n", log.source,
                           shown.size(), shown.rate_hz, detection.kicks.size())
            << fmt::format(
                   "band-pass {} taps, {}, group delay {:.3f} s, settle {:.3f} s (edge rows "
                   "marked settled=0)\n",
                   band["taps"].get<std::size_t>(), band["application"].get<std::string>(),
                   band["group_delay_s"].get<double>(), band["settle_time_s"].get<double>())
            << "wrote " << (dir / "signals.csv").string() << ", kicks.csv, analysis.json\n";
  return 0;
}

const CommandRegistration kRegistration{
    "analyze",
    make_command("the seed's filtered signals, modes and kick cycles of a log, as CSV for plotting",
                 declare, run_analyze)};

}  // namespace
}  // namespace divenav::cli
