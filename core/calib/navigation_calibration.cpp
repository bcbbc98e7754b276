#include "calib/navigation_calibration.hpp"

namespace divenav {

CalibrationSettings navigation_calibration_settings() {
  CalibrationSettings settings;
  settings.mag.max_hard_iron_sigma_uT = 1.0;
  settings.mag.max_soft_iron_sigma = 0.02;
  return settings;
}

NavigationCalibration calibrate_for_navigation(const SensorLog& log) {
  NavigationCalibration out{log, calibrate_device(log, navigation_calibration_settings()), false};
  if (out.calibration.estimated.any()) apply_calibration(out.calibrated, out.calibration);
  out.mag_uncalibrated = log.has_mag() && !out.calibration.estimated.mag_hard_iron;
  return out;
}

}  // namespace divenav
