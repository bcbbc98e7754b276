#pragma once
// Rotation helpers on Eigen quaternions. Convention (docs/conventions.md): q rotates device-frame
// vectors into East-North-Up; the device's forward axis is +x, its left axis +y, up +z.
#include <Eigen/Geometry>

namespace divenav {

// The quaternion exponential and logarithm of seed Appendix B, exact to rounding and fast: every
// filter step turns by a small angle, where a short Taylor series replaces sin, cos and atan2
// (four times cheaper; the filters call them several times per row).
// exp of a rotation vector (axis·angle, rad) as a unit quaternion: series below 0.1 rad (a
// 100 Hz step below 10 rad/s), sin/cos above.
[[nodiscard]] Eigen::Quaterniond exp_rotation(const Eigen::Vector3d& rotation_rad);
// The rotation vector of a unit quaternion (angle in [0, π]); q and −q give the same.
[[nodiscard]] Eigen::Vector3d log_rotation(const Eigen::Quaterniond& q);

// [v]×: the matrix of the cross product v × ·.
[[nodiscard]] Eigen::Matrix3d skew(const Eigen::Vector3d& v);

// Heading of the device's +x axis projected on the horizontal plane, degrees clockwise from north
// in [0, 360). Undefined (returns NaN) when +x points straight up or down.
[[nodiscard]] double heading_deg(const Eigen::Quaterniond& device_to_enu);

// Device attitude from heading (deg, clockwise from north), pitch (deg, nose up +) and roll (deg,
// right side down +, i.e. rotation about +x).
[[nodiscard]] Eigen::Quaterniond attitude_from_heading_pitch_roll(double heading_deg,
                                                                  double pitch_deg,
                                                                  double roll_deg);

// Wraps an angle in degrees to [0, 360).
[[nodiscard]] double wrap_360(double angle_deg);
// Wraps an angle in degrees to [-180, 180).
[[nodiscard]] double wrap_180(double angle_deg);

[[nodiscard]] constexpr double deg_to_rad(double deg) { return deg * 0.017453292519943295; }
[[nodiscard]] constexpr double rad_to_deg(double rad) { return rad * 57.29577951308232; }

}  // namespace divenav
