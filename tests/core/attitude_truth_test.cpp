// The orientation truth reader and the BROAD error metrics.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/orientation_error.hpp"
#include "eval/orientation_truth.hpp"
#include "io/input_error.hpp"
#include "math/rotation.hpp"

namespace divenav {
namespace {

void expect_error(const std::string& text, std::size_t line, std::size_t column,
                  const std::string& fragment) {
  try {
    (void)parse_orientation_truth(text, "truth.csv");
    FAIL() << "no error for:\n" << text;
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "truth.csv");
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_EQ(error.column(), column) << error.what();
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

TEST(AttitudeTruth, ReadsBroadRowsWithAndWithoutReference) {
  const OrientationTruth truth = parse_orientation_truth(
      "t,qw,qx,qy,qz,moving\n0.0,nan,nan,nan,nan,0.000000\n0.0035,1,0,0,0,1\n0.007,0.7071068,0,0,0."
      "7071068,0\n",
      "truth.csv");
  ASSERT_EQ(truth.size(), 3u);
  EXPECT_FALSE(truth.has_reference(0));
  EXPECT_EQ(truth.moving[0], 0);
  EXPECT_TRUE(truth.has_reference(1));
  EXPECT_EQ(truth.moving[1], 1);
  EXPECT_NEAR(heading_deg(truth.device_to_enu[2]), 0.0, 1e-5);  // +x turned from east to north
  EXPECT_NEAR(truth.device_to_enu[2].norm(), 1.0, 1e-15);
  EXPECT_EQ(truth.lines[2], 4u);
}

TEST(AttitudeTruth, ReadsSimulatorTruthWithoutMovingColumn) {
  const OrientationTruth truth = parse_orientation_truth(
      "t,east_m,north_m,up_m,qw,qx,qy,qz,heading_deg,mode\n0,0,0,0,1,0,0,0,90,rest\n0.01,0,0,0,1,0,"
      "0,0,90,kick\n",
      "truth.csv");
  ASSERT_EQ(truth.size(), 2u);
  EXPECT_EQ(truth.moving[0], 1);  // every row with a reference is scored
  EXPECT_TRUE(truth.has_reference(1));
}

TEST(AttitudeTruth, BadFilesNameLineAndColumn) {
  expect_error("t,qw,qx,qy\n0,1,0,0\n", 1, 1, "lacks the column 'qz'");
  expect_error("t,qw,qx,qy,qz,moving\n0,1,0,0,0,1\n0.1,1,nan,0,0,1\n", 3, 5, "partly empty");
  expect_error("t,qw,qx,qy,qz,moving\n0,2,0,0,0,1\n", 2, 3, "not a rotation");
  expect_error("t,qw,qx,qy,qz,moving\n0,1,0,0,0,2\n", 2, 11, "moving must be 0 or 1");
  expect_error("t,qw,qx,qy,qz,moving\n0,1,0,0,x,1\n", 2, 9, "'x' is not a finite number");
  expect_error("t,qw,qx,qy,qz,moving\n1,1,0,0,0,1\n0.5,1,0,0,0,1\n", 3, 1, "time goes backwards");
  expect_error("t,qw,qx,qy,qz,moving\n0,1,0,0,0,1\n0.1,1,0,0,0\n", 3, 1, "expected 6 fields");
}

TEST(AttitudeMetrics, SplitsTheErrorIntoHeadingAndInclination) {
  const Eigen::Quaterniond truth = attitude_from_heading_pitch_roll(70.0, 12.0, -8.0);
  // A pure heading error: a rotation about ENU up applied to the truth.
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(deg_to_rad(5.0), Eigen::Vector3d::UnitZ()) *
                                  truth);
  const OrientationErrorDeg heading_only = orientation_error(turned, truth);
  EXPECT_NEAR(heading_only.total_deg, 5.0, 1e-9);
  EXPECT_NEAR(heading_only.heading_deg, 5.0, 1e-9);
  EXPECT_NEAR(heading_only.inclination_deg, 0.0, 1e-6);
  // A pure tilt error: about a level ENU axis.
  const Eigen::Quaterniond tilted(
      Eigen::AngleAxisd(deg_to_rad(3.0), Eigen::Vector3d(1, 1, 0).normalized()) * truth);
  const OrientationErrorDeg tilt_only = orientation_error(tilted, truth);
  EXPECT_NEAR(tilt_only.total_deg, 3.0, 1e-9);
  EXPECT_NEAR(tilt_only.heading_deg, 0.0, 1e-9);
  EXPECT_NEAR(tilt_only.inclination_deg, 3.0, 1e-9);
  // q and −q are the same rotation.
  EXPECT_NEAR(orientation_error(Eigen::Quaterniond(-turned.coeffs()), truth).total_deg, 5.0, 1e-9);
}

TEST(AttitudeMetrics, RmseScoresOnlyMovingRowsAndCanShiftTheReference) {
  OrientationTruth truth;
  std::vector<Eigen::Quaterniond> estimate;
  for (int i = 0; i < 10; ++i) {
    truth.t_s.push_back(i * 0.1);
    truth.device_to_enu.push_back(attitude_from_heading_pitch_roll(10.0 * i, 0, 0));
    truth.moving.push_back(i >= 2);
    truth.lines.push_back(static_cast<std::size_t>(i + 2));
    // The estimate is the truth one row late, plus 2° of heading on row 0 (not scored).
    estimate.push_back(
        attitude_from_heading_pitch_roll(10.0 * (i - 1) + (i == 0 ? 2.0 : 0.0), 0, 0));
  }
  const OrientationRmse late = orientation_rmse(estimate, truth);
  EXPECT_EQ(late.samples, 8u);
  EXPECT_NEAR(late.heading_deg, 10.0, 1e-9);
  EXPECT_NEAR(late.inclination_deg, 0.0, 1e-6);
  const OrientationRmse shifted = orientation_rmse(estimate, truth, 1);
  EXPECT_NEAR(shifted.total_deg, 0.0, 1e-6);
  EXPECT_NEAR(mean_heading_offset_deg(estimate, truth), 10.0,
              1e-9);  // estimate turned CCW = behind
  EXPECT_THROW((void)orientation_rmse({}, truth), std::invalid_argument);
}

}  // namespace
}  // namespace divenav
