#pragma once
// Keeps a filter's covariance a covariance (issue 15, "never wrong silently"): symmetric, finite
// and positive semi-definite. Rounding in long Kalman and Rauch–Tung–Striebel recursions can
// leave a small negative eigenvalue, which then grows without bound; a NaN or an infinity in the
// input would spread through every later estimate. The check is a pivoted LDLᵀ (cheap, every
// epoch); only a failing matrix is taken apart into eigenvalues and rebuilt with a floor.
#include <Eigen/Core>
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
[[nodiscard]] CovarianceState keep_covariance(Eigen::MatrixXd& p, double t_s, double floor,
                                              CovarianceHealth& health);

template <int N>
[[nodiscard]] CovarianceState keep_covariance(Eigen::Matrix<double, N, N>& p, double t_s,
                                              double floor, CovarianceHealth& health) {
  Eigen::MatrixXd dynamic = p;
  const CovarianceState state = keep_covariance(dynamic, t_s, floor, health);
  p = dynamic;
  return state;
}

}  // namespace divenav
