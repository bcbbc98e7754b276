#include "calib/navigation_calibration.hpp"

#include <cmath>
#include <sstream>

#include "math/rotation.hpp"

namespace divenav {

CalibrationSettings navigation_calibration_settings() {
  CalibrationSettings settings;
  settings.mag.max_hard_iron_sigma_uT = 1.0;
  settings.mag.max_soft_iron_sigma = 0.02;
  return settings;
}

CalibrationSettings last_resort_mag_settings() {
  CalibrationSettings settings = navigation_calibration_settings();
  settings.estimate_gyro_bias = false;
  settings.estimate_accel = false;
  settings.measure_noise = false;
  settings.mag.max_dilution = 400.0;
  settings.mag.max_hard_iron_sigma_uT = 3.0;
  settings.mag.max_soft_iron_sigma = 0.05;
  settings.mag.max_sphere_excess = 1e9;  // a sphere that ignores the soft iron beats no fit
  return settings;
}

double compass_heading_sigma_deg(const MagQuality& quality, bool soft_iron_estimated) {
  if (quality.field_strength_uT <= 0.0) return 0.0;
  const double horizontal_field_uT = 0.5 * quality.field_strength_uT;
  const double hard_rad =
      kMagSigmaUnderstatement * quality.hard_iron_sigma_uT / horizontal_field_uT;
  // Soft iron left uncorrected by a sphere fit: a phone's few per cent, as its sphere excess
  // shows; counted as 5 %.
  const double soft_rad =
      soft_iron_estimated ? kMagSigmaUnderstatement * quality.soft_iron_sigma : 0.05;
  return rad_to_deg(std::hypot(hard_rad, soft_rad));
}

namespace {

void take_magnetometer_part(DeviceCalibration& into, const DeviceCalibration& from) {
  into.mag_hard_iron_uT = from.mag_hard_iron_uT;
  into.mag_soft_iron = from.mag_soft_iron;
  into.estimated.mag_hard_iron = from.estimated.mag_hard_iron;
  into.estimated.mag_soft_iron = from.estimated.mag_soft_iron;
  into.report.mag = from.report.mag;
}

}  // namespace

NavigationCalibration calibrate_for_navigation(const SensorLog& log) {
  NavigationCalibration out{calibrate_device(log, navigation_calibration_settings()), false};
  if (log.has_mag() && !out.calibration.estimated.mag_hard_iron) {
    const DeviceCalibration last = calibrate_device(log, last_resort_mag_settings());
    if (last.estimated.mag_hard_iron) {
      take_magnetometer_part(out.calibration, last);
      out.mag_last_resort = true;
      std::ostringstream note;
      note.precision(2);
      note << "magnetometer: last-resort fit used ("
           << (last.estimated.mag_soft_iron ? "ellipsoid" : "sphere, soft iron ignored")
           << ", hard-iron standard error " << last.report.mag.hard_iron_sigma_uT
           << " uT, dilution " << last.report.mag.dilution
           << "): headings are less certain, the ellipses allow for it";
      out.calibration.report.notes.push_back(note.str());
    }
  }
  out.mag_uncalibrated = log.has_mag() && !out.calibration.estimated.mag_hard_iron;
  if (out.calibration.estimated.mag_hard_iron) {
    out.compass_heading_sigma_deg = compass_heading_sigma_deg(
        out.calibration.report.mag, out.calibration.estimated.mag_soft_iron);
  }
  return out;
}

SensorLog calibrated_copy(const SensorLog& log, const NavigationCalibration& calibration) {
  SensorLog out = log;
  if (calibration.calibration.estimated.any()) apply_calibration(out, calibration.calibration);
  return out;
}

}  // namespace divenav
