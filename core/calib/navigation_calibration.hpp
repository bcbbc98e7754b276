#pragma once
// The device calibration `divenav process` applies before navigating, shared with the commands
// that score the orientation methods (`divenav evaluate-attitude --calibrate`) so that a score
// on a simulated dive is the score of what `process` would estimate.
#include "calib/device_calibration.hpp"
#include "io/sensor_log.hpp"

namespace divenav {

// For navigation a looser magnetometer fit is still far better than none (a phone's 20 µT of
// hard iron against a 19 µT horizontal field is tens of degrees of heading): standard errors up
// to the calibration issue's own tolerance (1 µT, 2 %) are accepted, not the strict defaults
// meant for a device profile.
[[nodiscard]] CalibrationSettings navigation_calibration_settings();

struct NavigationCalibration {
  SensorLog calibrated;  // the input with `calibration` applied (a copy: the input is untouched)
  DeviceCalibration calibration;
  // The log has a magnetometer but no hard iron could be estimated: its compass may be off by
  // tens of degrees.
  bool mag_uncalibrated = false;
};

// Gyro bias, accelerometer bias/scale and magnetometer hard/soft iron from the log itself (its
// rests and surface figure-eight); what the data cannot support stays uncorrected and is named
// in calibration.report.notes.
[[nodiscard]] NavigationCalibration calibrate_for_navigation(const SensorLog& log);

}  // namespace divenav
