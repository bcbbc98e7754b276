#pragma once
// Keeps a filter's covariance a covariance (issue 15, "never wrong silently"): symmetric, finite
// and positive semi-definite. Rounding in long Kalman and Rauch–Tung–Striebel recursions can
// leave a small negative eigenvalue, which then grows without bound; a NaN or an infinity in the
// input would spread through every later estimate. The check is a pivoted LDLᵀ (cheap, every
// epoch); only a failing matrix is taken apart into eigenvalues and rebuilt with a floor.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>

namespace divenav {

struct CovarianceHealth {
  std::size_t repairs = 0;  // matrices whose negative eigenvalues were floored
  double first_repair_t_s = std::numeric_limits<double>::quiet_NaN();
  double most_negative_eigenvalue = 0.0;  // before repair
  // "" when nothing was repaired, else one line naming `what`, the count and the first time.
  [[nodiscard]] std::string warning(const std::string& what) const;
};

// Outcome of keep_covariance.
enum class CovarianceState { healthy, repaired, not_finite };

// Symmetrises `p`; when it is not positive semi-definite (an LDLᵀ pivot below −tolerance·trace)
// rebuilds it from its eigenvalues, each at least `floor`. A non-finite entry cannot be repaired:
// `p` is left as it is and not_finite returned, for the caller to report with the time.
// Fixed sizes are checked as they are: the dead reckoning checks a 6×6 after every epoch's
// prediction, update and smoothing step, and a copy into a heap-allocated MatrixXd each time
// cost as much as the filter itself (about 0.5 G instructions on a 2-hour dive).
template <int N>
[[nodiscard]] CovarianceState keep_covariance(Eigen::Matrix<double, N, N>& p, double t_s,
                                              double floor, CovarianceHealth& health) {
  using Matrix = Eigen::Matrix<double, N, N>;
  // Relative size of a negative pivot that is rounding, not a broken matrix.
  constexpr double kPivotTolerance = 1e-12;
  if (!p.allFinite()) return CovarianceState::not_finite;
  p = 0.5 * (p + p.transpose()).eval();
  const double scale = std::max(p.diagonal().cwiseAbs().sum(), std::numeric_limits<double>::min());
  const Eigen::LDLT<Matrix> ldlt(p);
  if (ldlt.info() == Eigen::Success && ldlt.vectorD().minCoeff() >= -kPivotTolerance * scale) {
    return CovarianceState::healthy;
  }
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(p);
  const double lowest = eigen.eigenvalues().minCoeff();
  if (lowest >= -kPivotTolerance * scale) return CovarianceState::healthy;
  if (health.repairs == 0) health.first_repair_t_s = t_s;
  ++health.repairs;
  health.most_negative_eigenvalue = std::min(health.most_negative_eigenvalue, lowest);
  const Eigen::Matrix<double, N, 1> floored = eigen.eigenvalues().cwiseMax(floor);
  p = eigen.eigenvectors() * floored.asDiagonal() * eigen.eigenvectors().transpose();
  return CovarianceState::repaired;
}

}  // namespace divenav
