#include "pipeline/process.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "io/input_error.hpp"
#include "math/rotation.hpp"
#include "pipeline/depth_from_pressure.hpp"
#include "attitude/attitude_estimation.hpp"
#include "attitude/compass.hpp"
#include "calib/navigation_calibration.hpp"
#include "modes/mode_detector.hpp"
#include "pipeline/imu_rows.hpp"
#include "position/foot_zupt.hpp"
#include "position/kick_speed_model.hpp"
#include "position/strapdown_integrator.hpp"

namespace divenav {

Platform platform_from_string(const std::string& name) {
  if (name == "diver") return Platform::diver;
  if (name == "foot") return Platform::foot;
  if (name == "vehicle") return Platform::vehicle;
  throw std::invalid_argument("unknown platform '" + name + "' (known: diver, foot, vehicle)");
}

std::string to_string(Platform platform) {
  switch (platform) {
    case Platform::diver: return "diver";
    case Platform::foot: return "foot";
    case Platform::vehicle: return "vehicle";
  }
  return "?";
}

namespace {

// The stages share this context; each reads what earlier ones wrote.
struct Context {
  const SensorLog& log;
  const ProcessSettings& settings;
  const ProgressCallback& progress;
  const std::atomic<bool>* cancel;
  SensorLog calibrated;  // the log with the device calibration applied (the input is never touched)
  ImuRows rows;
  std::vector<SurfaceFix> fixes;  // sorted by time
  std::optional<Georeference> georeference;
  double gravity_mps2 = 9.80665;
  double latitude_deg = 45.0;
  Track track;
  DiveSummary summary;
  bool heading_absolute = false;
  bool mag_uncalibrated = false;  // hard iron unknown: the compass may be off by tens of degrees
  double compass_heading_sigma_deg = 0.0;  // what the magnetometer correction may leave
  std::shared_ptr<const HeadingComparison> headings;

  void stage(double fraction, const std::string& name) const {
    if (cancel && cancel->load()) throw ProcessCancelled();
    if (progress) progress(fraction, name);
  }
};

std::optional<Eigen::Vector3d> metadata_vector(const SensorLog& log, const std::string& key) {
  const auto text = log.meta(key);
  if (!text) return std::nullopt;
  std::istringstream in(*text);
  Eigen::Vector3d v;
  if (!(in >> v.x() >> v.y() >> v.z())) {
    throw InputError(log.source, 0, 0, "metadata '" + key + "' needs three numbers, got '" + *text + "'");
  }
  return v;
}

std::optional<Eigen::Quaterniond> metadata_quaternion(const SensorLog& log, const std::string& key) {
  const auto text = log.meta(key);
  if (!text) return std::nullopt;
  std::istringstream in(*text);
  double w = 0, x = 0, y = 0, z = 0;
  if (!(in >> w >> x >> y >> z)) {
    throw InputError(log.source, 0, 0, "metadata '" + key + "' needs four numbers qw qx qy qz");
  }
  return Eigen::Quaterniond(w, x, y, z).normalized();
}

void prepare(Context& c) {
  c.rows = gather_imu_rows(c.calibrated);
  c.fixes = c.log.fixes;
  c.fixes.insert(c.fixes.end(), c.settings.extra_fixes.begin(), c.settings.extra_fixes.end());
  std::sort(c.fixes.begin(), c.fixes.end(), [](const SurfaceFix& a, const SurfaceFix& b) { return a.t_s < b.t_s; });
  if (!c.fixes.empty()) {
    c.georeference.emplace(c.fixes.front().lat_deg, c.fixes.front().lon_deg);
    c.latitude_deg = c.fixes.front().lat_deg;
    c.gravity_mps2 = normal_gravity_mps2(c.latitude_deg);
  } else if (const auto latitude = c.log.meta("latitude_deg")) {
    c.latitude_deg = std::stod(*latitude);
    c.gravity_mps2 = normal_gravity_mps2(c.latitude_deg);
    c.summary.not_estimated.push_back(
        "geographic position: no GPS fix, the track is in metres from the start only");
  } else {
    c.gravity_mps2 = normal_gravity_mps2(45.0);
    c.summary.warnings.push_back("site latitude unknown (no fix, no 'latitude_deg' metadata): "
                                 "normal gravity taken at 45°");
    c.summary.not_estimated.push_back(
        "geographic position: no GPS fix, the track is in metres from the start only");
  }
  c.track.resize(c.rows.size());
  c.track.t_s = c.rows.t_s;
  if (!c.rows.temp_c.empty()) c.track.temp_c = c.rows.temp_c;
  if (c.georeference) c.track.origin = c.georeference->origin();
}

void estimate_depth(Context& c) {
  if (!c.rows.depth_m.empty()) {
    c.track.depth_m = c.rows.depth_m;
    return;
  }
  if (c.rows.pressure_hpa.empty()) {
    c.summary.not_estimated.push_back("depth: the log has no pressure or depth column");
    return;
  }
  DepthSettings settings;
  settings.water = c.settings.water;
  settings.surface_pressure_hpa = c.settings.surface_pressure_hpa;
  settings.gravity_mps2 = c.gravity_mps2;
  DepthEstimate depth = depth_from_pressure(c.rows.t_s, c.rows.pressure_hpa, settings);
  c.track.depth_m = std::move(depth.depth_m);
  for (auto& w : depth.warnings) c.summary.warnings.push_back(c.log.source + ": " + w);
}

// Gyro bias, accelerometer bias/scale and magnetometer hard/soft iron from the log itself
// (rests, the surface figure-eight); what the data cannot support is reported, not guessed.
void calibrate(Context& c) {
  NavigationCalibration calibration = calibrate_for_navigation(c.log);
  c.calibrated = std::move(calibration.calibrated);
  for (const auto& note : calibration.calibration.report.notes) c.summary.warnings.push_back("calibration: " + note);
  c.mag_uncalibrated = calibration.mag_uncalibrated;
  c.compass_heading_sigma_deg = calibration.compass_heading_sigma_deg;
  if (c.mag_uncalibrated) {
    c.summary.warnings.push_back(
        "magnetometer not calibrated (no usable calibration motion): headings may be biased by "
        "tens of degrees; the ellipses allow for it");
  }
}

std::vector<double> pick_rows(const std::vector<double>& per_log_row, const ImuRows& rows) {
  std::vector<double> out(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) out[i] = per_log_row[rows.log_row[i]];
  return out;
}

// The seed's vehicle experiments integrate the (calibrated) gyro alone from the initial
// attitude: a board's accelerations would pull any gravity correction off the vertical.
void integrate_vehicle_attitude(Context& c) {
  Eigen::Quaterniond initial = Eigen::Quaterniond::Identity();
  if (const auto known = metadata_quaternion(c.log, "initial_attitude_q")) {
    initial = *known;
  } else {
    // Mean specific force and field over the first half second: the device starts at rest.
    Eigen::Vector3d accel = Eigen::Vector3d::Zero();
    Eigen::Vector3d mag = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    std::size_t m = 0;
    for (std::size_t i = 0; i < c.rows.size() && c.rows.t_s[i] - c.rows.t_s[0] <= 0.5; ++i, ++n) {
      accel += c.rows.accel_mps2[i];
      if (!c.rows.mag_uT.empty() && !c.rows.mag_uT[i].hasNaN()) {
        mag += c.rows.mag_uT[i];
        ++m;
      }
    }
    initial = m > 0 ? attitude_from_gravity_and_field(accel / n, mag / m, c.settings.declination_deg.value_or(0.0))
                    : attitude_from_gravity(accel / n);
  }
  const bool instantaneous = c.log.meta("sample_timing").value_or("") == "instantaneous";
  c.track.device_to_enu = integrate_gyro_attitude(
      c.rows.t_s, c.rows.gyro_radps, initial,
      instantaneous ? SampleTiming::instantaneous : SampleTiming::interval_mean);
  for (std::size_t i = 0; i < c.rows.size(); ++i) c.track.heading_deg[i] = heading_deg(c.track.device_to_enu[i]);
  c.heading_absolute = !c.rows.mag_uT.empty();
}

void estimate_orientation(Context& c) {
  AttitudeSettings settings;
  settings.setup.declination_deg = c.settings.declination_deg.value_or(0.0);
  if (!c.settings.declination_deg && c.log.has_mag()) {
    c.summary.warnings.push_back("magnetic declination not given (--declination): headings are magnetic");
  }
  // Instantaneous samples (the simulator's, or a device that says so) integrate best with the
  // mean of the two end rates; interval means with the end sample.
  settings.strapdown.sampling = rate_sampling_for(c.log);
  if (c.settings.platform == Platform::vehicle && !c.settings.attitude_method) {
    integrate_vehicle_attitude(c);
    return;
  }
  const AttitudeMethod method = c.settings.attitude_method.value_or(kBestAttitudeMethod);
  const AttitudeEstimate estimate = estimate_attitude(c.calibrated, method, settings);
  for (const auto& w : estimate.warnings) c.summary.warnings.push_back("attitude: " + w);
  if (!estimate.absolute_heading) {
    c.summary.not_estimated.push_back("absolute heading: no magnetometer, headings are relative to the start");
  }
  c.heading_absolute = estimate.absolute_heading;
  Eigen::Quaterniond correction = Eigen::Quaterniond::Identity();
  if (const auto known = metadata_quaternion(c.log, "initial_attitude_q")) {
    // A recorded initial attitude (the seed's experiments) replaces the estimated start.
    correction = *known * estimate.device_to_enu[c.rows.log_row.front()].conjugate();
  }
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    c.track.device_to_enu[i] = (correction * estimate.device_to_enu[c.rows.log_row[i]]).normalized();
    c.track.heading_deg[i] = heading_deg(c.track.device_to_enu[i]);
  }
  c.track.heading_sigma_deg = pick_rows(estimate.heading_sigma_deg, c.rows);
  if (c.settings.compare_headings) {
    c.headings = std::make_shared<const HeadingComparison>(compare_headings(c.calibrated, settings));
  }
}

// Each kick cycle's cadence over the rows it spans, from its start to the next cycle's.
std::vector<double> cadence_per_row(const ImuRows& rows, const std::vector<KickCycle>& kicks) {
  std::vector<double> cadence(rows.size(), 0.0);
  for (const KickCycle& kick : kicks) {
    auto i = static_cast<std::size_t>(std::lower_bound(rows.t_s.begin(), rows.t_s.end(), kick.t_s) - rows.t_s.begin());
    for (; i < rows.size() && rows.t_s[i] < kick.t_s + kick.period_s; ++i) cadence[i] = kick.cadence_hz;
  }
  return cadence;
}

std::vector<LocalFix> local_fixes(const Context& c) {
  std::vector<LocalFix> out;
  for (const SurfaceFix& fix : c.fixes) {
    const Eigen::Vector3d enu = c.georeference->to_enu_m(fix.lat_deg, fix.lon_deg);
    out.push_back({fix.t_s, enu.head<2>(), fix.sigma_m});
  }
  return out;
}

void reconstruct_diver(Context& c, const ModeDetection& modes) {
  const DeadReckoningSettings& dr = c.settings.dead_reckoning;
  DeadReckoningInput input;
  input.t_s = c.rows.t_s;
  input.heading_deg = c.track.heading_deg;
  input.heading_absolute = c.heading_absolute;
  std::vector<double> sigmas = c.track.heading_sigma_deg;
  std::nth_element(sigmas.begin(), sigmas.begin() + static_cast<std::ptrdiff_t>(sigmas.size() / 2), sigmas.end());
  input.heading_sigma_deg = sigmas[sigmas.size() / 2];
  // The attitude filter's σ knows its noise, not an uncalibrated compass's hard iron: a few
  // tens of µT against a ~20 µT horizontal field bends headings by up to ~45°.
  constexpr double kUncalibratedCompassSigma_deg = 25.0;
  if (c.mag_uncalibrated) input.heading_sigma_deg = std::max(input.heading_sigma_deg, kUncalibratedCompassSigma_deg);
  // Nor does it know how well the compass was calibrated: the fit's standard errors do.
  if (c.heading_absolute) input.heading_sigma_deg = std::hypot(input.heading_sigma_deg, c.compass_heading_sigma_deg);
  input.speed_per_stride = horizontal_speed_per_stride(c.rows.t_s, cadence_per_row(c.rows, modes.kicks),
                                                       c.track.depth_m, dr.stride_m, KickSpeedSettings{});
  if (c.georeference) input.fixes = local_fixes(c);
  if (input.fixes.size() < 2 && !c.settings.current_given) {
    c.summary.warnings.push_back("fewer than two GPS fixes: water current cannot be estimated; its prior (" +
                                 std::to_string(dr.current_sigma_mps) + " m/s 1σ) widens the ellipses");
  }
  const DeadReckoningResult result = reconstruct_dive(input, dr);
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const double up = std::isnan(c.track.depth_m[i]) ? 0.0 : -c.track.depth_m[i];
    c.track.position_enu_m[i] = {result.position_en_m[i].x(), result.position_en_m[i].y(), up};
    c.track.cov_en_m2[i] = result.cov_en_m2[i];
    c.track.speed_mps[i] = result.speed_mps[i];
  }
  c.summary.stride_m = result.stride_m;
  c.summary.stride_sigma_m = result.stride_sigma_m;
  c.summary.current_en_mps = result.current_en_mps;
  c.summary.current_sigma_en_mps = result.current_cov.diagonal().cwiseSqrt();
  for (const auto& w : result.warnings) c.summary.warnings.push_back(w);
}

// The seed's raw approach for short, well-calibrated cases (its skateboard): specific force
// integrated in the world frame from the recorded initial state, second-order scheme (§4.3.4).
void reconstruct_vehicle(Context& c) {
  StrapdownSettings settings;
  settings.latitude_deg = c.latitude_deg;
  const StrapdownTrack track = integrate_strapdown(
      c.rows.t_s, c.track.device_to_enu, c.rows.accel_mps2,
      metadata_vector(c.log, "initial_velocity_enu_mps").value_or(Eigen::Vector3d::Zero()),
      metadata_vector(c.log, "initial_position_enu_m").value_or(Eigen::Vector3d::Zero()), settings);
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    c.track.position_enu_m[i] = track.position_m[i];
    c.track.speed_mps[i] = track.velocity_mps[i].head<2>().norm();
    if (std::isnan(c.track.depth_m[i])) c.track.depth_m[i] = -track.position_m[i].z();
  }
  c.summary.not_estimated.push_back("position uncertainty: raw strapdown has no error model here");
}

// A foot-mounted IMU: strapdown in a zero-velocity-update Kalman filter (position/foot_zupt).
void reconstruct_foot(Context& c) {
  FootSettings settings;
  settings.latitude_deg = c.latitude_deg;
  if (c.heading_absolute) {
    settings.initial_heading_deg = c.track.heading_deg.front();
    settings.initial_heading_sigma_deg = std::max(1.0, c.track.heading_sigma_deg.front());
  }
  const FootTrack foot = reconstruct_foot_track(c.calibrated, settings);
  const std::size_t first = std::min(foot.first_row, foot.size() - 1);
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    // Rows before the first stance (no alignment yet) take the first estimate.
    const std::size_t row = std::max(c.rows.log_row[i], first);
    c.track.position_enu_m[i] = foot.position_m[row];
    c.track.device_to_enu[i] = foot.device_to_enu[row];
    c.track.heading_deg[i] = heading_deg(foot.device_to_enu[row]);
    c.track.cov_en_m2[i] = foot.covariance_en_m2[row];
    c.track.speed_mps[i] = foot.velocity_mps[row].head<2>().norm();
    c.track.mode[i] = foot.stance[row] ? MotionMode::rest : MotionMode::kick;
    if (std::isnan(c.track.depth_m[i])) c.track.depth_m[i] = -foot.position_m[row].z();
  }
  c.summary.kicks = foot.stance_phases;
}

}  // namespace

ProcessResult process_log(const SensorLog& log, const ProcessSettings& settings,
                          const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  Context c{log, settings, progress, cancel, {}, {}, {}, {}, 9.80665, 45.0, {}, {}};
  c.summary.source = log.source;
  c.summary.platform = to_string(settings.platform);
  c.summary.warnings = log.warnings;
  c.stage(0.0, "calibration");
  calibrate(c);
  c.stage(0.1, "reading rows");
  prepare(c);
  c.stage(0.1, "depth");
  estimate_depth(c);
  c.stage(0.2, "attitude");
  estimate_orientation(c);
  c.stage(0.5, "motion modes");
  const ModePlatform mode_platform = settings.platform == Platform::diver     ? ModePlatform::diver
                                     : settings.platform == Platform::vehicle ? ModePlatform::vehicle
                                                                              : ModePlatform::foot;
  const ModeDetection modes = detect_motion_modes(c.calibrated, mode_settings_for(mode_platform));
  for (std::size_t i = 0; i < c.rows.size(); ++i) c.track.mode[i] = modes.mode_per_row[c.rows.log_row[i]];
  c.summary.kicks = modes.kicks.size();
  if (!modes.features.unavailable.empty()) c.summary.warnings.push_back(c.log.source + ": " + modes.features.unavailable);
  c.stage(0.6, "position");
  if (settings.platform == Platform::diver) {
    reconstruct_diver(c, modes);
  } else if (settings.platform == Platform::vehicle) {
    reconstruct_vehicle(c);
  } else {
    reconstruct_foot(c);
  }
  c.stage(0.95, "summary");
  summarise_track(c.track, c.summary);
  c.stage(1.0, "done");
  return {std::move(c.track), std::move(c.summary), std::move(c.headings)};
}

}  // namespace divenav
