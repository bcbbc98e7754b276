#include "position/covariance_health.hpp"

#include <cstdio>

namespace divenav {

std::string CovarianceHealth::warning(const std::string& what) const {
  if (repairs == 0) return "";
  char line[256];
  std::snprintf(line, sizeof line,
                "%s: covariance lost positive definiteness %zu times (first at t = %.2f s, most "
                "negative eigenvalue %.3g): repaired by flooring its eigenvalues",
                what.c_str(), repairs, first_repair_t_s, most_negative_eigenvalue);
  return line;
}

}  // namespace divenav
