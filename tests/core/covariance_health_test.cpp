#include "position/covariance_health.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

namespace divenav {
namespace {

TEST(CovarianceHealth, LeavesAPositiveDefiniteMatrixAsItIs) {
  Eigen::Matrix3d p;
  p << 4, 1, 0, 1, 3, 0.5, 0, 0.5, 2;
  const Eigen::Matrix3d before = p;
  CovarianceHealth health;
  EXPECT_EQ(keep_covariance(p, 1.0, 0.0, health), CovarianceState::healthy);
  EXPECT_EQ((p - before).norm(), 0.0);
  EXPECT_EQ(health.repairs, 0u);
  EXPECT_EQ(health.warning("x"), "");
}

TEST(CovarianceHealth, AcceptsASingularButSemiDefiniteMatrix) {
  Eigen::Matrix2d p;
  p << 1, 1, 1, 1;  // eigenvalues 2 and 0: a perfectly correlated pair
  CovarianceHealth health;
  EXPECT_EQ(keep_covariance(p, 0.0, 0.0, health), CovarianceState::healthy);
}

TEST(CovarianceHealth, FloorsANegativeEigenvalueAndSaysWhen) {
  // Eigenvalues 3 and −1: what a subtractive smoother update can leave behind.
  Eigen::Matrix2d p;
  p << 1, 2, 2, 1;
  CovarianceHealth health;
  EXPECT_EQ(keep_covariance(p, 1158.0, 1e-6, health), CovarianceState::repaired);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(p);
  EXPECT_NEAR(eigen.eigenvalues()(0), 1e-6, 1e-12);
  EXPECT_NEAR(eigen.eigenvalues()(1), 3.0, 1e-12);
  EXPECT_EQ(health.repairs, 1u);
  EXPECT_DOUBLE_EQ(health.first_repair_t_s, 1158.0);
  EXPECT_NEAR(health.most_negative_eigenvalue, -1.0, 1e-12);
  EXPECT_NE(health.warning("dead reckoning").find("t = 1158.00 s"), std::string::npos);
}

TEST(CovarianceHealth, SymmetrisesRoundingAsymmetry) {
  Eigen::Matrix2d p;
  p << 2, 1 + 1e-9, 1, 2;
  CovarianceHealth health;
  EXPECT_EQ(keep_covariance(p, 0.0, 0.0, health), CovarianceState::healthy);
  EXPECT_EQ(p(0, 1), p(1, 0));
}

TEST(CovarianceHealth, ReportsNonFiniteEntriesInsteadOfRepairing) {
  Eigen::Matrix2d p;
  p << 1, NAN, NAN, 1;
  CovarianceHealth health;
  EXPECT_EQ(keep_covariance(p, 5.0, 0.0, health), CovarianceState::not_finite);
  p << 1, 0, 0, INFINITY;
  EXPECT_EQ(keep_covariance(p, 5.0, 0.0, health), CovarianceState::not_finite);
}

}  // namespace
}  // namespace divenav
