#include "math/rotation.hpp"

#include <cmath>
#include <limits>

namespace divenav {

Eigen::Quaterniond quaternion_from_rotation_vector(const Eigen::Vector3d& rotation_rad) {
  const double angle = rotation_rad.norm();
  if (angle < 1e-12) {
    // Second-order series keeps the small-angle case exact to rounding.
    Eigen::Quaterniond q(1.0, 0.5 * rotation_rad.x(), 0.5 * rotation_rad.y(),
                         0.5 * rotation_rad.z());
    return q.normalized();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_rad / angle));
}

Eigen::Vector3d rotation_vector_from_quaternion(const Eigen::Quaterniond& q) {
  Eigen::Quaterniond positive = q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
  const double sin_half = positive.vec().norm();
  if (sin_half < 1e-12) return 2.0 * positive.vec();
  const double angle = 2.0 * std::atan2(sin_half, positive.w());
  return positive.vec() * (angle / sin_half);
}

double wrap_360(double angle_deg) {
  double wrapped = std::fmod(angle_deg, 360.0);
  if (wrapped < 0.0) wrapped += 360.0;
  return wrapped >= 360.0 ? 0.0 : wrapped;
}

double wrap_180(double angle_deg) { return wrap_360(angle_deg + 180.0) - 180.0; }

double heading_deg(const Eigen::Quaterniond& device_to_enu) {
  // The east and north parts of the device's +x in ENU (the rotation matrix's first column),
  // without rotating a vector; compared squared, since std::hypot's care for overflow cost a
  // few percent of the attitude smoother, which takes every row's heading.
  const Eigen::Quaterniond& q = device_to_enu;
  const double east = 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z());
  const double north = 2.0 * (q.x() * q.y() + q.w() * q.z());
  if (east * east + north * north < 1e-18) return std::numeric_limits<double>::quiet_NaN();
  return wrap_360(rad_to_deg(std::atan2(east, north)));
}

Eigen::Quaterniond attitude_from_heading_pitch_roll(double heading, double pitch, double roll) {
  // Yaw about up measured counter-clockwise from east, then pitch (nose up = -rotation about +y),
  // then roll about the device's own +x.
  const double yaw_enu_rad = deg_to_rad(90.0 - heading);
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_enu_rad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(-deg_to_rad(pitch), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(deg_to_rad(roll), Eigen::Vector3d::UnitX()))
      .normalized();
}

}  // namespace divenav
