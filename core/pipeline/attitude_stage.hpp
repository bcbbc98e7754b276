#pragma once
// The attitude stage: the device's orientation on every grid row with the heading's 1σ, from the
// method the settings ask (attitude/attitude_estimation.hpp; the smoother by default), or for a
// vehicle without a chosen method the gyro integrated alone from its initial attitude (the
// seed's board experiments). The compass calibration's own uncertainty is carried beside the
// filter's σ: the filter knows its noise, not how well the hard iron was removed.
#include <memory>
#include <optional>

#include "attitude/attitude_estimate.hpp"
#include "calib/navigation_calibration.hpp"
#include "geo/site_declination.hpp"
#include "pipeline/process_settings.hpp"
#include "pipeline/sample_grid.hpp"
#include "pipeline/stage_notes.hpp"

namespace divenav {

struct AttitudeStageResult {
  // Per grid row: device_to_enu, heading_deg and heading_sigma_deg (NaN where the method gives
  // no σ: a vehicle's plain gyro integration).
  AttitudeEstimate estimate;
  // The magnetometer correction's 1σ heading error (0 without one), and whether the compass
  // kept its hard iron (then it may be off by tens of degrees).
  double compass_heading_sigma_deg = 0.0;
  bool compass_uncalibrated = false;
  // Every method's heading (ProcessSettings::compare_headings), the estimate's own series reused.
  std::shared_ptr<const HeadingComparison> comparison;
  StageNotes notes;
};

// The 1σ (rad/s) of the gyro bias the calibration removed, when it estimated one: the attitude
// setup then starts from a zero residual bias instead of estimating the bias a second time
// (SetupSettings::removed_gyro_bias_sigma_radps). Also for `evaluate-attitude --calibrate`, so
// that it scores what the pipeline estimates.
[[nodiscard]] std::optional<double> removed_gyro_bias_sigma_radps(
    const NavigationCalibration& calibration);

[[nodiscard]] AttitudeStageResult estimate_grid_attitude(const SampleGrid& grid,
                                                         const NavigationCalibration& calibration,
                                                         const ProcessSettings& settings,
                                                         const DeclinationChoice& declination);

}  // namespace divenav
