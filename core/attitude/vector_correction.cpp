#include "attitude/vector_correction.hpp"

#include <cmath>

#include "math/rotation.hpp"

namespace divenav {

Eigen::Quaterniond partial_smallest_rotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                             double alpha) {
  const Eigen::Vector3d axis = from.cross(to);
  const double sine = axis.norm();  // |from|·|to|·sin θ
  if (sine < 1e-12 * from.norm() * to.norm()) {
    // Parallel: nothing to do. Opposite: Eigen picks a perpendicular axis for the half turn.
    if (from.dot(to) >= 0.0) return Eigen::Quaterniond::Identity();
    return Eigen::Quaterniond::Identity().slerp(alpha,
                                                Eigen::Quaterniond::FromTwoVectors(from, to));
  }
  // Q^α is the rotation by α·θ about the same axis.
  const double cosine = from.dot(to);
  double theta = 0.0;
  if (cosine > 0.0 && sine < 0.1 * cosine) {
    // The corrections are small angles: atan(t) = t·(1 − t²/3 + t⁴/5 − t⁶/7), to 1e-9 for |t| <
    // 0.1.
    const double t = sine / cosine, t2 = t * t;
    theta = t * (1.0 - t2 * (1.0 / 3.0 - t2 * (1.0 / 5.0 - t2 * (1.0 / 7.0))));
  } else {
    theta = std::atan2(sine, cosine);
  }
  return exp_rotation(axis * (alpha * theta / sine));
}

Eigen::Quaterniond correct_towards_vector(const Eigen::Quaterniond& device_to_enu,
                                          const Eigen::Vector3d& reference_enu,
                                          const Eigen::Vector3d& measured_body, double alpha) {
  const Eigen::Vector3d predicted_body = device_to_enu.conjugate() * reference_enu;
  const Eigen::Quaterniond q_alpha =
      partial_smallest_rotation(predicted_body, measured_body, alpha);
  return (device_to_enu * q_alpha.conjugate()).normalized();
}

Eigen::Quaterniond correct_heading_towards_vector(const Eigen::Quaterniond& device_to_enu,
                                                  const Eigen::Vector3d& reference_enu,
                                                  const Eigen::Vector3d& measured_body,
                                                  double alpha) {
  // In ENU the measurement reads q·b; the rotation taking it to B about up, applied on the left,
  // is the device-frame Q^-α of correct_towards_vector seen from the earth frame.
  const Eigen::Vector3d measured_enu = device_to_enu * measured_body;
  const Eigen::Vector2d measured(measured_enu.x(), measured_enu.y());
  const Eigen::Vector2d reference(reference_enu.x(), reference_enu.y());
  if (measured.squaredNorm() < 1e-18 || reference.squaredNorm() < 1e-18) return device_to_enu;
  // The smallest rotation between two horizontal vectors is about up; its signed angle is
  // computed directly so that opposite vectors still turn about up, never about a level axis.
  const double theta = std::atan2(measured.x() * reference.y() - measured.y() * reference.x(),
                                  measured.dot(reference));
  const Eigen::Quaterniond q_alpha(Eigen::AngleAxisd(alpha * theta, Eigen::Vector3d::UnitZ()));
  return (q_alpha * device_to_enu).normalized();
}

}  // namespace divenav
