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

// When even those are refused, a last-resort fit: a poorly conditioned ellipsoid (or a sphere
// that ignores soft iron) still removes most of a phone's hard iron. Its weakness is carried
// by `compass_heading_sigma_deg`, never hidden.
[[nodiscard]] CalibrationSettings last_resort_mag_settings();

// What the log supports, not applied: the pipeline applies it to its sample grid
// (pipeline/sample_grid.hpp) as it gathers the rows, so the log is never copied whole.
struct NavigationCalibration {
  DeviceCalibration calibration;
  // The log has a magnetometer but no hard iron could be estimated: its compass may be off by
  // tens of degrees.
  bool mag_uncalibrated = false;
  bool mag_last_resort = false;  // the magnetometer correction came from the last-resort fit
  // 1σ heading error the magnetometer correction may leave (0 without a correction): from the
  // fit's standard errors (see compass_heading_sigma_deg).
  double compass_heading_sigma_deg = 0.0;
};

// Heading error left by a fit with these standard errors: a hard-iron error δh across a
// horizontal field B_h turns the compass by up to δh/B_h, a soft-iron error ε by up to ε. The
// fit's own standard errors understate its errors 2-4 times where coverage is partial (see
// MagCalibrationSettings), so they are scaled by kMagSigmaUnderstatement; B_h is taken as half
// the total field (a dip of 60°) when the dip is not known.
inline constexpr double kMagSigmaUnderstatement = 3.0;
[[nodiscard]] double compass_heading_sigma_deg(const MagQuality& quality, bool soft_iron_estimated);

// Gyro bias, accelerometer bias/scale and magnetometer hard/soft iron from the log itself (its
// rests and surface figure-eight); what the data cannot support stays uncorrected and is named
// in calibration.report.notes.
[[nodiscard]] NavigationCalibration calibrate_for_navigation(const SensorLog& log);

// A copy of the whole log with the calibration applied (when it estimated anything), for the
// commands that score a method on every row of a log against its truth.
[[nodiscard]] SensorLog calibrated_copy(const SensorLog& log,
                                        const NavigationCalibration& calibration);

}  // namespace divenav
