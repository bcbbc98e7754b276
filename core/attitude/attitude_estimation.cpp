#include "attitude/attitude_estimation.hpp"

#include <cmath>
#include <stdexcept>

#include "math/rotation.hpp"

namespace divenav {
namespace {

constexpr std::array<std::pair<AttitudeMethod, std::string_view>, 5> kNames{{
    {AttitudeMethod::strapdown, "strapdown"},
    {AttitudeMethod::complementary, "complementary"},
    {AttitudeMethod::linear_kf, "linear-kf"},
    {AttitudeMethod::ekf, "ekf"},
    {AttitudeMethod::smoother, "smoother"},
}};

std::vector<double> headings_of(const std::vector<Eigen::Quaterniond>& orientation) {
  std::vector<double> out;
  out.reserve(orientation.size());
  for (const auto& q : orientation) out.push_back(heading_deg(q));
  return out;
}

// Gyro-only heading uncertainty: initial σ, angle random walk N²t, residual bias σ_b²t², bias
// random walk K²t³/3 (the integral of a random walk).
std::vector<double> gyro_heading_sigma_deg(const SensorLog& log, const AttitudeSetup& setup,
                                           double initial_sigma_deg) {
  const double n2 = std::pow(setup.noise.gyro_noise_radps_rthz, 2);
  const double b2 = std::pow(setup.gyro_bias_sigma_radps, 2);
  const double k2 = std::pow(setup.noise.gyro_bias_walk_radps_rts, 2);
  const double s02 = std::pow(deg_to_rad(initial_sigma_deg), 2);
  std::vector<double> out;
  out.reserve(log.size());
  for (const double t : log.t_s) {
    const double dt = t - log.t_s.front();
    out.push_back(rad_to_deg(std::sqrt(s02 + n2 * dt + b2 * dt * dt + k2 * dt * dt * dt / 3.0)));
  }
  return out;
}

std::vector<Eigen::Quaterniond> strapdown_orientation(const SensorLog& log,
                                                      const AttitudeSetup& setup,
                                                      const RotationStrapdownSettings& settings) {
  std::vector<Eigen::Vector3d> rates(setup.gyro_radps.begin(), setup.gyro_radps.end());
  for (auto& rate : rates) rate -= setup.gyro_bias_radps;
  return integrate_rates(log.t_s, rates, setup.initial_attitude, settings);
}

double initial_heading_sigma_deg(const AttitudeSetup& setup, const AttitudeSettings& settings) {
  if (!setup.absolute_heading) return 0.0;
  return setup.initial_from_rest ? settings.ekf.initial_heading_sigma_deg
                                 : settings.ekf.unknown_heading_sigma_deg;
}

void fill_diagnostics(const AttitudeSetup& setup, AttitudeEstimate& estimate) {
  estimate.absolute_heading = setup.absolute_heading;
  estimate.initial_gyro_bias_radps = setup.gyro_bias_radps;
  estimate.final_gyro_bias_radps = setup.gyro_bias_radps;
  estimate.noise = setup.noise;
  estimate.rest = setup.rest;
  estimate.reference = setup.reference;
  estimate.magnetometer_lag = setup.mag_lag;
  estimate.warnings = setup.warnings;
}

void take_ekf(EkfRun run, AttitudeEstimate& estimate) {
  estimate.device_to_enu = std::move(run.device_to_enu);
  estimate.heading_sigma_deg = std::move(run.heading_sigma_deg);
  estimate.final_gyro_bias_radps = run.final_gyro_bias_radps;
  estimate.accel_used = std::move(run.accel_fused);
  estimate.mag_used = std::move(run.mag_fused);
}

}  // namespace

std::string_view to_string(AttitudeMethod method) {
  for (const auto& [value, name] : kNames) {
    if (value == method) return name;
  }
  return "unknown";
}

std::optional<AttitudeMethod> attitude_method_from_string(std::string_view name) {
  if (name == "best") return kBestAttitudeMethod;
  for (const auto& [value, text] : kNames) {
    if (text == name) return value;
  }
  return std::nullopt;
}

const std::vector<AttitudeMethod>& all_attitude_methods() {
  static const std::vector<AttitudeMethod> methods{
      AttitudeMethod::strapdown, AttitudeMethod::complementary, AttitudeMethod::linear_kf,
      AttitudeMethod::ekf, AttitudeMethod::smoother};
  return methods;
}

std::string attitude_method_names() {
  std::string out;
  for (const auto& [value, name] : kNames) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

AttitudeEstimate estimate_attitude(const SensorLog& log, AttitudeMethod method,
                                   const AttitudeSettings& settings) {
  const AttitudeSetup setup = prepare_attitude_setup(log, settings.setup);
  AttitudeEstimate estimate;
  estimate.method = method;
  fill_diagnostics(setup, estimate);
  switch (method) {
    case AttitudeMethod::strapdown:
      estimate.device_to_enu = strapdown_orientation(log, setup, settings.strapdown);
      estimate.heading_sigma_deg =
          gyro_heading_sigma_deg(log, setup, initial_heading_sigma_deg(setup, settings));
      break;
    case AttitudeMethod::complementary: {
      ComplementaryRun run = run_complementary(log, setup, settings.complementary);
      estimate.device_to_enu = std::move(run.device_to_enu);
      estimate.heading_sigma_deg = std::move(run.heading_sigma_deg);
      estimate.accel_used = std::move(run.accel_used);
      estimate.mag_used = std::move(run.mag_used);
      break;
    }
    case AttitudeMethod::linear_kf: {
      HeadingKalmanRun run = run_heading_kalman(log, setup, settings.linear_kf);
      estimate.device_to_enu = std::move(run.device_to_enu);
      estimate.heading_sigma_deg = std::move(run.heading_sigma_deg);
      estimate.mag_used.reserve(log.size());
      for (const double compass : run.compass_heading_deg)
        estimate.mag_used.push_back(!std::isnan(compass));
      break;
    }
    case AttitudeMethod::ekf:
      take_ekf(run_ekf(log, setup, settings.ekf), estimate);
      break;
    case AttitudeMethod::smoother: {
      SmootherRun run = smooth_attitude(log, setup, settings.ekf, settings.smoother);
      estimate.accel_used = std::move(run.forward.accel_fused);
      estimate.mag_used = std::move(run.forward.mag_fused);
      estimate.device_to_enu = std::move(run.device_to_enu);
      estimate.heading_sigma_deg = std::move(run.heading_sigma_deg);
      estimate.final_gyro_bias_radps = run.initial_gyro_bias_radps;
      break;
    }
  }
  estimate.heading_deg = headings_of(estimate.device_to_enu);
  return estimate;
}

const HeadingSeries* HeadingComparison::find(std::string_view name) const {
  for (const auto& one : series) {
    if (one.name == name) return &one;
  }
  return nullptr;
}

namespace {

// The comparison's name of a method's series ("gyro" is the strapdown integration).
std::string_view series_name(AttitudeMethod method) {
  return method == AttitudeMethod::strapdown ? "gyro" : to_string(method);
}

}  // namespace

HeadingComparison compare_headings(const SensorLog& log, const AttitudeSettings& settings,
                                   const AttitudeEstimate* already) {
  const AttitudeSetup setup = prepare_attitude_setup(log, settings.setup);
  HeadingComparison out;
  out.t_s = log.t_s;
  out.absolute_heading = setup.absolute_heading;
  const AttitudeMethod reference = already ? already->method : kBestAttitudeMethod;
  // A method's series: the estimate already made, or a run now.
  const auto reuse = [&](AttitudeMethod method) { return already && already->method == method; };
  const auto add = [&](AttitudeMethod method, const auto& run) {
    HeadingSeries series{std::string(series_name(method)), {}, {}, method == reference};
    if (reuse(method)) {
      series.heading_deg = already->heading_deg;
      series.sigma_deg = already->heading_sigma_deg;
    } else {
      run(series);
    }
    out.series.push_back(std::move(series));
  };
  add(AttitudeMethod::strapdown, [&](HeadingSeries& series) {
    series.heading_deg = headings_of(strapdown_orientation(log, setup, settings.strapdown));
    series.sigma_deg =
        gyro_heading_sigma_deg(log, setup, initial_heading_sigma_deg(setup, settings));
  });
  // The linear filter gives the compass series too: it runs even when its own is reused.
  HeadingKalmanRun linear = run_heading_kalman(log, setup, settings.linear_kf);
  out.series.push_back(
      {"compass", std::move(linear.compass_heading_deg), std::move(linear.compass_sigma_deg)});
  add(AttitudeMethod::complementary, [&](HeadingSeries& series) {
    ComplementaryRun run = run_complementary(log, setup, settings.complementary);
    series.heading_deg = headings_of(run.device_to_enu);
    series.sigma_deg = std::move(run.heading_sigma_deg);
  });
  add(AttitudeMethod::linear_kf, [&](HeadingSeries& series) {
    series.heading_deg = std::move(linear.heading_deg);
    series.sigma_deg = std::move(linear.heading_sigma_deg);
  });
  add(AttitudeMethod::ekf, [&](HeadingSeries& series) {
    EkfRun run = run_ekf(log, setup, settings.ekf);
    series.heading_deg = headings_of(run.device_to_enu);
    series.sigma_deg = std::move(run.heading_sigma_deg);
  });
  add(AttitudeMethod::smoother, [&](HeadingSeries& series) {
    SmootherRun run = smooth_attitude(log, setup, settings.ekf, settings.smoother);
    series.heading_deg = headings_of(run.device_to_enu);
    series.sigma_deg = std::move(run.heading_sigma_deg);
  });
  return out;
}

}  // namespace divenav
