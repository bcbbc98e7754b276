#include "pipeline/attitude_stage.hpp"

#include <limits>

#include "attitude/attitude_estimation.hpp"
#include "attitude/compass.hpp"
#include "attitude/strapdown.hpp"
#include "math/rotation.hpp"
#include "pipeline/log_metadata.hpp"

namespace divenav {
namespace {

std::vector<double> headings_of(const std::vector<Eigen::Quaterniond>& orientation) {
  std::vector<double> out;
  out.reserve(orientation.size());
  for (const auto& q : orientation) out.push_back(heading_deg(q));
  return out;
}

// The start of a board ride: the recorded initial attitude, else gravity (and the field) averaged
// over the first half second, when the device is at rest.
Eigen::Quaterniond initial_vehicle_attitude(const SensorLog& rows, double declination_deg) {
  if (const auto known = metadata_quaternion(rows, "initial_attitude_q")) return *known;
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
  Eigen::Vector3d mag = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  std::size_t m = 0;
  for (std::size_t i = 0; i < rows.size() && rows.t_s[i] - rows.t_s[0] <= 0.5; ++i, ++n) {
    accel += rows.accel_mps2[i];
    if (rows.has_mag() && !rows.mag_uT[i].hasNaN()) {
      mag += rows.mag_uT[i];
      ++m;
    }
  }
  return m > 0 ? attitude_from_gravity_and_field(accel / n, mag / m, declination_deg)
               : attitude_from_gravity(accel / n);
}

// The seed's vehicle experiments integrate the (calibrated) gyro alone from the initial
// attitude: a board's accelerations would pull any gravity correction off the vertical.
AttitudeEstimate integrate_vehicle_attitude(const SensorLog& rows, double declination_deg) {
  AttitudeEstimate estimate;
  estimate.method = AttitudeMethod::strapdown;
  estimate.device_to_enu =
      integrate_rates(rows.t_s, rows.gyro_radps,
                      initial_vehicle_attitude(rows, declination_deg),
                      {StrapdownScheme::quaternion, rows.sample_timing(), true});
  estimate.heading_deg = headings_of(estimate.device_to_enu);
  estimate.heading_sigma_deg.assign(rows.size(), std::numeric_limits<double>::quiet_NaN());
  estimate.absolute_heading = rows.has_mag();
  return estimate;
}

// A recorded initial attitude (the seed's experiments) replaces the estimated start: the whole
// run is turned by the difference, and its headings follow.
void apply_recorded_start(const SensorLog& rows, AttitudeEstimate& estimate) {
  const auto known = metadata_quaternion(rows, "initial_attitude_q");
  if (!known) return;
  const Eigen::Quaterniond correction = *known * estimate.device_to_enu.front().conjugate();
  for (auto& q : estimate.device_to_enu) q = (correction * q).normalized();
  estimate.heading_deg = headings_of(estimate.device_to_enu);
}

}  // namespace

std::optional<double> removed_gyro_bias_sigma_radps(const NavigationCalibration& calibration) {
  if (!calibration.calibration.estimated.gyro_bias) return std::nullopt;
  return calibration.calibration.report.gyro_bias_sigma_radps.maxCoeff();
}

AttitudeStageResult estimate_grid_attitude(const SampleGrid& grid,
                                           const NavigationCalibration& calibration,
                                           const ProcessSettings& settings,
                                           const DeclinationChoice& declination) {
  const SensorLog& rows = grid.samples;
  AttitudeStageResult result;
  result.compass_heading_sigma_deg = calibration.compass_heading_sigma_deg;
  result.compass_uncalibrated = calibration.mag_uncalibrated;
  if (settings.platform == Platform::vehicle && !settings.attitude_method) {
    result.estimate = integrate_vehicle_attitude(rows, declination.declination_deg);
    return result;
  }
  AttitudeSettings attitude;
  attitude.setup.declination_deg = declination.declination_deg;
  if (declination.model_field) {
    attitude.setup.model_dip_deg = declination.model_field->field.inclination_deg;
  }
  // Instantaneous samples (the simulator's, or a device that says so) integrate best with the
  // mean of the two end rates; interval means with the end sample.
  attitude.strapdown.timing = rows.sample_timing();
  attitude.setup.removed_gyro_bias_sigma_radps = removed_gyro_bias_sigma_radps(calibration);
  const AttitudeMethod method = settings.attitude_method.value_or(kBestAttitudeMethod);
  result.estimate = estimate_attitude(rows, method, attitude);
  for (const auto& w : result.estimate.warnings) result.notes.warnings.push_back("attitude: " + w);
  if (!result.estimate.absolute_heading) {
    result.notes.not_estimated.push_back(
        "absolute heading: no magnetometer, headings are relative to the start");
  }
  if (settings.compare_headings) {
    result.comparison = std::make_shared<const HeadingComparison>(
        compare_headings(rows, attitude, &result.estimate));
  }
  apply_recorded_start(rows, result.estimate);
  return result;
}

}  // namespace divenav
