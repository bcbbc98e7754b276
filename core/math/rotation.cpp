#include "math/rotation.hpp"

#include <cmath>
#include <limits>

namespace divenav {

namespace {

// Squared arguments below which the series are exact to rounding (next term < 1e-16 relative).
constexpr double kExpSeriesLimit2 = 0.01;
constexpr double kLogSeriesLimit2 = 1e-3;

}  // namespace

Eigen::Quaterniond exp_rotation(const Eigen::Vector3d& rotation_rad) {
  const double angle2 = rotation_rad.squaredNorm();
  if (angle2 < kExpSeriesLimit2) {
    // cos(θ/2) and sin(θ/2)/θ to the θ⁸ term: the next terms are below 1e-17 at θ = 0.1.
    // Constant reciprocals, not divisions: the chain of divisions was a third of this function's
    // time (it runs several times per row in the smoother); the rounding is of the same order.
    const double h2 = 0.25 * angle2;
    const double w =
        1.0 - h2 * (1.0 / 2.0) *
                  (1.0 - h2 * (1.0 / 12.0) * (1.0 - h2 * (1.0 / 30.0) * (1.0 - h2 * (1.0 / 56.0))));
    const double k =
        0.5 * (1.0 - h2 * (1.0 / 6.0) *
                         (1.0 - h2 * (1.0 / 20.0) *
                                    (1.0 - h2 * (1.0 / 42.0) * (1.0 - h2 * (1.0 / 72.0)))));
    return Eigen::Quaterniond(w, k * rotation_rad.x(), k * rotation_rad.y(), k * rotation_rad.z());
  }
  const double angle = std::sqrt(angle2);
  const double k = std::sin(0.5 * angle) / angle;
  return Eigen::Quaterniond(std::cos(0.5 * angle), k * rotation_rad.x(), k * rotation_rad.y(),
                            k * rotation_rad.z());
}

Eigen::Vector3d log_rotation(const Eigen::Quaterniond& q) {
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;
  const double w = sign * q.w();
  const Eigen::Vector3d v = sign * q.vec();
  const double s2 = v.squaredNorm() / (w * w);  // tan²(θ/2)
  if (s2 < kLogSeriesLimit2) {
    // θ = 2·atan(s), s = |v|/w: 2·(v/w)·(1 − s²/3 + s⁴/5 − s⁶/7 + s⁸/9).
    const double k =
        2.0 / w * (1.0 - s2 * (1.0 / 3.0 - s2 * (1.0 / 5.0 - s2 * (1.0 / 7.0 - s2 * (1.0 / 9.0)))));
    return k * v;
  }
  const double sin_half = v.norm();
  return v * (2.0 * std::atan2(sin_half, w) / sin_half);
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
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
