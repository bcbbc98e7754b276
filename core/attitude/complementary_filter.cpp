#include "attitude/complementary_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "attitude/magnetometer_lag.hpp"
#include "attitude/strapdown.hpp"
#include "attitude/vector_correction.hpp"
#include "geo/earth_model.hpp"
#include "math/rotation.hpp"

namespace divenav {
namespace {

constexpr double kMaxElapsed_s = 0.2;

// The gain for a correction `elapsed_s` after the previous one. After a long gap (a rejected
// stretch) one sample must not snap the estimate onto itself: the elapsed time is capped.
double gain(double elapsed_s, double time_constant_s) {
  elapsed_s = std::min(elapsed_s, kMaxElapsed_s);
  if (!(time_constant_s > 0.0)) return 1.0;
  const double x = elapsed_s / time_constant_s;
  // 1 − e^(−x), by its series for the small steps of every sample.
  return x < 0.01 ? x * (1.0 - x * 0.5 * (1.0 - x * (1.0 / 3.0) * (1.0 - x * 0.25)))
                  : 1.0 - std::exp(-x);
}

// Heading uncertainty of the filter (docs/benchmarks-attitude.md, "uncertainty"): a random part
// that follows the first-order filter's recursion with the gyro's angle random walk in and the
// compass noise through the gain; the response to the residual gyro bias (which grows like t
// without corrections and settles at τ with them); and the compass error no filter averages.
class HeadingVariance {
 public:
  HeadingVariance(const AttitudeSetup& setup, double systematic_deg)
      : arw2_(setup.noise.gyro_noise_radps_rthz * setup.noise.gyro_noise_radps_rthz),
        bias2_(setup.gyro_bias_sigma_radps * setup.gyro_bias_sigma_radps),
        walk2_(setup.noise.gyro_bias_walk_radps_rts * setup.noise.gyro_bias_walk_radps_rts),
        systematic2_(setup.absolute_heading ? std::pow(deg_to_rad(systematic_deg), 2) : 0.0),
        compass_sample2_(
            std::pow(setup.noise.mag_noise_uT / setup.reference.horizontal_field_uT(), 2)) {}

  void step(double dt_s) {
    random_ += arw2_ * dt_s;
    bias2_ += walk2_ * dt_s;
    bias_response_s_ += dt_s;
  }
  void corrected(double alpha) {
    const double keep = 1.0 - alpha;
    random_ = keep * keep * random_ + alpha * alpha * compass_sample2_;
    bias_response_s_ *= keep;
  }
  [[nodiscard]] double sigma_deg() const {
    const double bias_part = bias_response_s_ * bias_response_s_ * bias2_;
    return rad_to_deg(std::sqrt(random_ + bias_part + systematic2_));
  }

 private:
  double arw2_, bias2_, walk2_, systematic2_, compass_sample2_;
  double random_ = 0.0;
  double bias_response_s_ = 0.0;
};

}  // namespace

ComplementaryFilter::ComplementaryFilter(const Eigen::Quaterniond& initial,
                                         const ComplementarySettings& settings)
    : q_(initial.normalized()), settings_(settings) {}

void ComplementaryFilter::integrate(const Eigen::Vector3d& rate_radps, double dt_s) {
  last_step_ = exp_rotation(rate_radps * dt_s);
  q_ = (q_ * last_step_).normalized();
}

void ComplementaryFilter::correct_tilt(const Eigen::Vector3d& accel_body, double elapsed_s) {
  q_ = correct_towards_vector(q_, Eigen::Vector3d::UnitZ(), accel_body.normalized(),
                              gain(elapsed_s, settings_.tilt_time_constant_s));
}

void ComplementaryFilter::correct_heading(const Eigen::Vector3d& mag_body,
                                          const Eigen::Vector3d& reference_enu, double elapsed_s) {
  const double alpha = gain(elapsed_s, settings_.heading_time_constant_s);
  q_ = settings_.heading_only_magnetometer
           ? correct_heading_towards_vector(q_, reference_enu, mag_body, alpha)
           : correct_towards_vector(q_, reference_enu.normalized(), mag_body.normalized(), alpha);
}

ComplementaryRun run_complementary(const SensorLog& log, const AttitudeSetup& setup,
                                   const ComplementarySettings& settings, bool use_magnetometer) {
  const std::size_t rows = log.size();
  ComplementaryRun out;
  out.device_to_enu.reserve(rows);
  out.heading_sigma_deg.reserve(rows);
  out.accel_used.assign(rows, 0);
  out.mag_used.assign(rows, 0);
  const bool magnetometer = use_magnetometer && setup.absolute_heading;
  const Eigen::Vector3d reference_enu = field_enu_uT(
      {setup.declination_deg, setup.reference.dip_deg, std::max(setup.reference.field_uT, 1.0)});
  ComplementaryFilter filter(setup.initial_attitude, settings);
  const FieldTest field_test(setup.reference, settings.gate);
  HeadingVariance variance(setup, magnetometer ? settings.compass_systematic_deg : 0.0);
  double last_accel_s = log.t_s.front();
  double last_mag_s = log.t_s.front();
  LagCompensator lag(magnetometer ? setup.mag_lag.lag_s : 0.0);
  for (std::size_t row = 0; row < rows; ++row) {
    const double t_s = log.t_s[row];
    if (row > 0) {
      const double dt_s = std::max(0.0, t_s - log.t_s[row - 1]);
      filter.integrate(setup.gyro_radps[row] - setup.gyro_bias_radps, dt_s);
      variance.step(dt_s);
    }
    lag.step_by(t_s, row > 0 ? filter.last_step_rotation() : Eigen::Quaterniond::Identity());
    const Eigen::Vector3d& accel = log.accel_mps2[row];
    if (!accel.hasNaN() && accel_near_gravity(accel, setup.reference, settings.gate)) {
      filter.correct_tilt(accel, t_s - last_accel_s);
      last_accel_s = t_s;
      out.accel_used[row] = 1;
    }
    const Eigen::Vector3d mag =
        magnetometer ? lag.compensate(setup.mag_uT[row]) : Eigen::Vector3d::Constant(std::nan(""));
    const Eigen::Vector3d up_body = filter.device_to_enu().conjugate() * Eigen::Vector3d::UnitZ();
    if (!mag.hasNaN() && field_test.undisturbed(mag, up_body)) {
      const double elapsed_s = t_s - last_mag_s;
      filter.correct_heading(mag, reference_enu, elapsed_s);
      variance.corrected(gain(elapsed_s, settings.heading_time_constant_s));
      last_mag_s = t_s;
      out.mag_used[row] = 1;
    }
    out.device_to_enu.push_back(filter.device_to_enu());
    out.heading_sigma_deg.push_back(variance.sigma_deg());
  }
  return out;
}

}  // namespace divenav
