// Strapdown integrators against exact solutions (seed §4.3, App. B; Woodman 2007 §6.1).
#include "attitude/strapdown.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "math/rotation.hpp"

namespace divenav {
namespace {

double angle_between_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return rad_to_deg(a.angularDistance(b));
}

std::vector<double> times(double duration_s, double dt_s) {
  std::vector<double> t;
  const auto steps = static_cast<std::size_t>(std::llround(duration_s / dt_s));
  for (std::size_t i = 0; i <= steps; ++i) t.push_back(static_cast<double>(i) * dt_s);
  return t;
}

const RotationStrapdownSettings kQuaternion{StrapdownScheme::quaternion,
                                            SampleTiming::interval_mean};
const RotationStrapdownSettings kMatrix{StrapdownScheme::rotation_matrix,
                                        SampleTiming::interval_mean};

TEST(AttitudeStrapdown, ConstantRateIsExactForBothSchemes) {
  const Eigen::Vector3d rate(0.3, -0.2, 0.5);
  const std::vector<double> t = times(4.0, 0.01);
  const std::vector<Eigen::Vector3d> rates(t.size(), rate);
  const Eigen::Quaterniond start = attitude_from_heading_pitch_roll(40.0, 10.0, -5.0);
  const Eigen::Quaterniond exact = start * exp_rotation(rate * 4.0);
  for (const auto& settings : {kQuaternion, kMatrix}) {
    const auto q = integrate_rates(t, rates, start, settings);
    EXPECT_LT(angle_between_deg(q.back(), exact), 1e-9);
    EXPECT_NEAR(q.back().norm(), 1.0, 1e-12);
  }
}

TEST(AttitudeStrapdown, WoodmanUpdateIsRodriguesIncludingTinyAngles) {
  for (const double angle : {1.3, 1e-3, 1e-5, 1e-9}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
    const Eigen::Matrix3d updated =
        woodman_rotation_update(Eigen::Matrix3d::Identity(), axis * angle, 1.0);
    const Eigen::Matrix3d exact = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT((updated - exact).norm(), 1e-14) << angle;
  }
}

// Seed §4.3.6: rotations about different axes do not commute. 90° about x then 90° about y
// (body axes) is Rx·Ry; the other order ends 120° away from it.
TEST(AttitudeStrapdown, SequenceOfRotationsAboutDifferentAxesFollowsTheOrder) {
  const double quarter_turn_rate = M_PI / 2.0;  // rad/s for 1 s
  const std::vector<double> t = times(2.0, 0.001);
  std::vector<Eigen::Vector3d> x_then_y, y_then_x;
  for (const double time : t) {
    const bool first = time <= 1.0 + 1e-9;  // the sample at the end of a step sets that step
    x_then_y.push_back(first ? Eigen::Vector3d(quarter_turn_rate, 0, 0)
                             : Eigen::Vector3d(0, quarter_turn_rate, 0));
    y_then_x.push_back(first ? Eigen::Vector3d(0, quarter_turn_rate, 0)
                             : Eigen::Vector3d(quarter_turn_rate, 0, 0));
  }
  const Eigen::Quaterniond rx(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond ry(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  for (const auto& settings : {kQuaternion, kMatrix}) {
    const auto a = integrate_rates(t, x_then_y, Eigen::Quaterniond::Identity(), settings).back();
    const auto b = integrate_rates(t, y_then_x, Eigen::Quaterniond::Identity(), settings).back();
    EXPECT_LT(angle_between_deg(a, rx * ry), 1e-8);
    EXPECT_LT(angle_between_deg(b, ry * rx), 1e-8);
    EXPECT_NEAR(angle_between_deg(a, b), 120.0, 1e-6);
    // Device +x ends along ENU +y after x-then-y (Ry takes it down, Rx then north), and points
    // down after y-then-x.
    EXPECT_LT(((a * Eigen::Vector3d::UnitX()) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-8);
    EXPECT_LT(((b * Eigen::Vector3d::UnitX()) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-8);
  }
}

// A rate that varies within each step: q(t) = Rz(a·t)·Rx(b·sin(c·t)), whose body rate is
// Rx(−b sin ct)·(a e_z) + b·c·cos(ct)·e_x exactly.
Eigen::Quaterniond coning(double t) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.8 * t, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(0.6 * std::sin(2.0 * t), Eigen::Vector3d::UnitX()));
}
Eigen::Vector3d coning_rate(double t) {
  const Eigen::Matrix3d rx =
      Eigen::AngleAxisd(0.6 * std::sin(2.0 * t), Eigen::Vector3d::UnitX()).toRotationMatrix();
  return rx.transpose() * Eigen::Vector3d(0, 0, 0.8) +
         Eigen::Vector3d(0.6 * 2.0 * std::cos(2.0 * t), 0, 0);
}

double coning_error_deg(double dt_s, const RotationStrapdownSettings& settings) {
  const std::vector<double> t = times(5.0, dt_s);
  std::vector<Eigen::Vector3d> rates;
  for (const double time : t) rates.push_back(coning_rate(time));
  return angle_between_deg(integrate_rates(t, rates, coning(0.0), settings).back(), coning(5.0));
}

// Least-squares slope of log(error) against log(step).
double fitted_order(const RotationStrapdownSettings& settings) {
  std::vector<double> x, y;
  for (const double dt : {0.02, 0.01, 0.005, 0.0025}) {
    x.push_back(std::log(dt));
    y.push_back(std::log(coning_error_deg(dt, settings)));
  }
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(AttitudeStrapdown, OneRateSamplePerStepIsFirstOrder) {
  EXPECT_NEAR(fitted_order(kQuaternion), 1.0, 0.05);
  EXPECT_NEAR(fitted_order(kMatrix), 1.0, 0.05);
  EXPECT_LT(coning_error_deg(0.01, kQuaternion), 1.0);
}

TEST(AttitudeStrapdown, MeanOfTheStepsRatesIsSecondOrder) {
  EXPECT_NEAR(fitted_order({StrapdownScheme::quaternion, SampleTiming::instantaneous}), 2.0, 0.1);
  EXPECT_NEAR(fitted_order({StrapdownScheme::rotation_matrix, SampleTiming::instantaneous}), 2.0,
              0.1);
}

TEST(AttitudeStrapdown, HeldRatesRepeatThePreviousSample) {
  const double nan = std::nan("");
  const std::vector<Eigen::Vector3d> rates{Eigen::Vector3d::Constant(nan), Eigen::Vector3d(1, 2, 3),
                                           Eigen::Vector3d::Constant(nan),
                                           Eigen::Vector3d(4, 5, 6)};
  const auto held = held_rates(rates);
  EXPECT_EQ(held[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(held[2], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(held[3], Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(held_rates({Eigen::Vector3d::Constant(nan)})[0], Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace divenav
