#include "position/covariance_health.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

namespace divenav {
namespace {

// Relative size of a negative pivot that is rounding, not a broken matrix.
constexpr double kPivotTolerance = 1e-12;

}  // namespace

std::string CovarianceHealth::warning(const std::string& what) const {
  if (repairs == 0) return "";
  char line[256];
  std::snprintf(line, sizeof line,
                "%s: covariance lost positive definiteness %zu times (first at t = %.2f s, most "
                "negative eigenvalue %.3g): repaired by flooring its eigenvalues",
                what.c_str(), repairs, first_repair_t_s, most_negative_eigenvalue);
  return line;
}

CovarianceState keep_covariance(Eigen::MatrixXd& p, double t_s, double floor,
                                CovarianceHealth& health) {
  if (!p.allFinite()) return CovarianceState::not_finite;
  p = 0.5 * (p + p.transpose()).eval();
  const double scale = std::max(p.diagonal().cwiseAbs().sum(), std::numeric_limits<double>::min());
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(p);
  if (ldlt.info() == Eigen::Success && ldlt.vectorD().minCoeff() >= -kPivotTolerance * scale) {
    return CovarianceState::healthy;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(p);
  const double lowest = eigen.eigenvalues().minCoeff();
  if (lowest >= -kPivotTolerance * scale) return CovarianceState::healthy;
  if (health.repairs == 0) health.first_repair_t_s = t_s;
  ++health.repairs;
  health.most_negative_eigenvalue = std::min(health.most_negative_eigenvalue, lowest);
  const Eigen::VectorXd floored = eigen.eigenvalues().cwiseMax(floor);
  p = eigen.eigenvectors() * floored.asDiagonal() * eigen.eigenvectors().transpose();
  return CovarianceState::repaired;
}

}  // namespace divenav
