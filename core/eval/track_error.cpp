#include "eval/track_error.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "math/rotation.hpp"

namespace divenav {
namespace {

std::size_t nearest_row(const std::vector<double>& t_s, double t) {
  const auto it = std::lower_bound(t_s.begin(), t_s.end(), t);
  if (it == t_s.end()) return t_s.size() - 1;
  const auto i = static_cast<std::size_t>(it - t_s.begin());
  return (i > 0 && t - t_s[i - 1] < *it - t) ? i - 1 : i;
}

// The estimate's positions expressed in the truth's frame.
std::vector<Eigen::Vector2d> in_truth_frame(const Track& estimate, const Track& truth) {
  std::vector<Eigen::Vector2d> out(estimate.size());
  if (!estimate.origin || !truth.origin) {
    for (std::size_t i = 0; i < estimate.size(); ++i) out[i] = estimate.position_enu_m[i].head<2>();
    return out;
  }
  const Georeference from(estimate.origin->lat_deg, estimate.origin->lon_deg);
  const Georeference to(truth.origin->lat_deg, truth.origin->lon_deg);
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const LatLon p =
        from.to_lat_lon(estimate.position_enu_m[i].x(), estimate.position_enu_m[i].y());
    out[i] = to.to_enu_m(p.lat_deg, p.lon_deg).head<2>();
  }
  return out;
}

// νᵀ P⁻¹ ν; a singular covariance holds only a zero offset.
double mahalanobis_sq(const Eigen::Matrix2d& cov_en_m2, const Eigen::Vector2d& offset_en_m) {
  const Eigen::LDLT<Eigen::Matrix2d> factor(cov_en_m2);
  if (factor.info() != Eigen::Success || !(cov_en_m2.determinant() > 0.0)) {
    return offset_en_m.norm() < 1e-9 ? 0.0 : std::numeric_limits<double>::infinity();
  }
  return offset_en_m.dot(factor.solve(offset_en_m));
}

}  // namespace

TrackError compare_tracks(const Track& estimate, const Track& truth, double from_s) {
  TrackError report;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    report.truth_distance_m +=
        (truth.position_enu_m[i] - truth.position_enu_m[i - 1]).head<2>().norm();
  }
  const auto positions = in_truth_frame(estimate, truth);
  double sum_sq = 0.0;
  double heading_sq = 0.0;
  double depth_sq = 0.0;
  std::size_t heading_rows = 0;
  std::size_t depth_rows = 0;
  std::size_t inside = 0;
  std::vector<double> distances_sq;
  distances_sq.reserve(estimate.size());
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    if (estimate.t_s[i] < from_s) continue;
    const std::size_t j = nearest_row(truth.t_s, estimate.t_s[i]);
    const Eigen::Vector2d offset = truth.position_enu_m[j].head<2>() - positions[i];
    const double error = offset.norm();
    sum_sq += error * error;
    report.max_horizontal_m = std::max(report.max_horizontal_m, error);
    report.final_horizontal_m = error;
    inside += inside_ellipse_95(estimate.cov_en_m2[i], offset) ? 1 : 0;
    distances_sq.push_back(mahalanobis_sq(estimate.cov_en_m2[i], offset));
    const double heading_error = wrap_180(estimate.heading_deg[i] - truth.heading_deg[j]);
    if (!std::isnan(heading_error)) {
      heading_sq += heading_error * heading_error;
      ++heading_rows;
    }
    const double depth_error = estimate.depth_m[i] - truth.depth_m[j];
    if (!std::isnan(depth_error)) {
      depth_sq += depth_error * depth_error;
      ++depth_rows;
    }
    ++report.rows;
  }
  if (report.rows == 0) return report;
  const double rows = static_cast<double>(report.rows);
  report.rms_horizontal_m = std::sqrt(sum_sq / rows);
  report.coverage_95 = static_cast<double>(inside) / rows;
  const auto middle = distances_sq.begin() + static_cast<std::ptrdiff_t>(distances_sq.size() / 2);
  std::nth_element(distances_sq.begin(), middle, distances_sq.end());
  report.median_mahalanobis_sq = *middle;
  report.heading_rms_deg =
      heading_rows ? std::sqrt(heading_sq / static_cast<double>(heading_rows)) : NAN;
  report.depth_rms_m = depth_rows ? std::sqrt(depth_sq / static_cast<double>(depth_rows)) : NAN;
  if (report.truth_distance_m > 0.0) {
    report.rms_percent_of_distance = 100.0 * report.rms_horizontal_m / report.truth_distance_m;
    report.final_percent_of_distance = 100.0 * report.final_horizontal_m / report.truth_distance_m;
  }
  return report;
}

}  // namespace divenav
