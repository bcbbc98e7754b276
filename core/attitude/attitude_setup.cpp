#include "attitude/attitude_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "attitude/compass.hpp"
#include "attitude/strapdown.hpp"
#include "math/rotation.hpp"

namespace divenav {
namespace {

// Turn-on bias of a consumer MEMS gyro is within about ±0.6 °/s: the prior without a rest.
constexpr double kUnknownBiasSigmaRadps = 0.01;

RestRows initial_window(const SensorLog& log, double window_s) {
  RestRows window{0, 0};
  while (window.end < log.size() && log.t_s[window.end] - log.t_s[0] <= window_s) ++window.end;
  window.end = std::max<std::size_t>(window.end, 1);
  return window;
}

// Mean gyro over the rest and the standard error of that mean (per axis, largest axis).
void set_bias_from_rest(const SensorLog& log, const RestRows& rest, AttitudeSetup& setup) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (std::size_t i = rest.begin; i < rest.end; ++i) {
    if (log.gyro_radps[i].hasNaN()) continue;
    sum += log.gyro_radps[i];
    ++count;
  }
  if (count == 0) return;
  setup.gyro_bias_radps = sum / static_cast<double>(count);
  const double dt_s = setup.median_interval_s;
  const double sample_sigma = setup.noise.gyro_noise_radps_rthz / std::sqrt(dt_s);
  setup.gyro_bias_sigma_radps =
      std::max(sample_sigma / std::sqrt(static_cast<double>(count)), 1e-5);
}

Eigen::Quaterniond level_attitude_heading_zero(const Eigen::Vector3d& accel_body) {
  const Eigen::Quaterniond tilt = attitude_from_gravity(accel_body);
  return (rotation_about_up(heading_deg(tilt)) * tilt).normalized();
}

// Measures (or takes) the magnetometer's lag.
void measure_lag(const SensorLog& log, const SetupSettings& settings, AttitudeSetup& setup) {
  setup.mag_uT = log.mag_uT;
  if (!log.has_mag()) return;
  if (settings.magnetometer_lag_s) {
    setup.mag_lag.lag_s = *settings.magnetometer_lag_s;
    return;
  }
  setup.mag_lag = estimate_magnetometer_lag(log, setup.gyro_radps, setup.gyro_bias_radps,
                                            setup.initial_attitude, setup.reference, settings.lag);
  if (setup.mag_lag.lag_s < 0.0) {
    setup.warnings.push_back("the magnetometer reads " +
                             std::to_string(-1e3 * setup.mag_lag.lag_s) +
                             " ms ahead of the gyro: not compensated (only a delay can be)");
    setup.mag_lag.lag_s = 0.0;
  }
}

// The start's field against the whole log's robust median and the geomagnetic model's dip.
void check_reference_field(const SensorLog& log, const SetupSettings& settings,
                           AttitudeSetup& setup) {
  if (!setup.reference.has_field()) return;
  const auto robust = robust_field(log, setup.reference.gravity_mps2);
  if (!robust) return;
  const DisturbanceGateSettings& tolerance = settings.reference_check;
  const bool strength_off = std::abs(setup.reference.field_uT - robust->field_uT) >
                            tolerance.field_tolerance * robust->field_uT;
  const bool dip_off =
      std::abs(setup.reference.dip_deg - robust->dip_deg) > tolerance.dip_tolerance_deg;
  char text[300];
  if (strength_off || dip_off) {
    std::snprintf(
        text, sizeof text,
        "the field at the start (%.1f µT, dip %.1f°) is far from the log's median (%.1f µT, "
        "dip %.1f°): a disturbed start; the disturbance test uses the median",
        setup.reference.field_uT, setup.reference.dip_deg, robust->field_uT, robust->dip_deg);
    setup.warnings.emplace_back(text);
    setup.reference.field_uT = robust->field_uT;
    setup.reference.dip_deg = robust->dip_deg;
  }
  if (settings.model_dip_deg &&
      std::abs(robust->dip_deg - *settings.model_dip_deg) > tolerance.dip_tolerance_deg) {
    std::snprintf(text, sizeof text,
                  "the log's field dips %.1f° where the geomagnetic model says %.1f°: magnetometer "
                  "calibration or the whole site disturbed",
                  robust->dip_deg, *settings.model_dip_deg);
    setup.warnings.emplace_back(text);
  }
}

}  // namespace

AttitudeSetup prepare_attitude_setup(const SensorLog& log, const SetupSettings& settings) {
  if (log.size() < 2) throw std::invalid_argument("attitude: the log needs at least two rows");
  AttitudeSetup setup;
  setup.declination_deg = settings.declination_deg;
  const bool gyro_complete = std::none_of(log.gyro_radps.begin(), log.gyro_radps.end(),
                                          [](const Eigen::Vector3d& g) { return g.hasNaN(); });
  if (gyro_complete) {
    setup.gyro_radps = log.gyro_radps;
  } else {
    setup.held_gyro_storage = held_rates(log.gyro_radps);
    setup.gyro_radps = setup.held_gyro_storage;
  }
  setup.median_interval_s = log.median_interval_s();
  setup.still = still_rows(log, settings.rest);
  setup.rest = first_rest_segment(log.t_s, setup.still, settings.rest.min_duration_s);
  const bool rest_at_start =
      setup.rest && log.t_s[setup.rest->begin] - log.t_s[0] <= settings.max_rest_start_s;
  const RestRows start =
      rest_at_start ? *setup.rest : initial_window(log, settings.initial_window_s);
  const std::optional<FieldReference> reference = field_reference(log, start);
  if (!reference)
    throw std::invalid_argument("attitude: no accelerometer sample at the start of the log");
  setup.reference = *reference;
  check_reference_field(log, settings, setup);

  setup.noise = settings.default_noise;
  if (settings.measured_noise) {
    setup.noise = *settings.measured_noise;
  } else if (setup.rest) {
    setup.noise = estimate_imu_noise(log, *setup.rest, settings.default_noise);
  } else {
    setup.warnings.push_back("no rest segment: default noise figures used (" +
                             describe(setup.noise) + ")");
  }
  if (settings.removed_gyro_bias_sigma_radps) {
    setup.gyro_bias_sigma_radps = std::max(*settings.removed_gyro_bias_sigma_radps, 1e-5);
  } else if (setup.rest) {
    set_bias_from_rest(log, *setup.rest, setup);
  } else {
    setup.gyro_bias_sigma_radps = kUnknownBiasSigmaRadps;
    setup.warnings.push_back("no rest segment: gyro bias starts at 0 and is learned on the way");
  }

  setup.absolute_heading = setup.reference.has_field();
  setup.initial_from_rest = rest_at_start;
  if (setup.absolute_heading) {
    setup.initial_attitude = attitude_from_gravity_and_field(
        setup.reference.accel_body_mps2, setup.reference.mag_body_uT, settings.declination_deg);
  }
  if (!setup.absolute_heading || setup.initial_attitude.coeffs().hasNaN()) {
    setup.absolute_heading = false;
    setup.initial_attitude = level_attitude_heading_zero(setup.reference.accel_body_mps2);
    setup.warnings.push_back(log.has_mag() ? "magnetometer unusable at the start: headings are "
                                             "relative to the initial heading (0)"
                                           : "no magnetometer: headings are relative to the "
                                             "initial heading (0)");
  }
  measure_lag(log, settings, setup);
  if (!rest_at_start) {
    setup.warnings.push_back(
        "the log does not start at rest: the initial attitude is the mean of "
        "the first " +
        std::to_string(settings.initial_window_s) + " s");
  }
  return setup;
}

}  // namespace divenav
