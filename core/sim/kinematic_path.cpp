#include "sim/kinematic_path.hpp"

#include <algorithm>
#include <cmath>

#include "math/rotation.hpp"

namespace divenav {

void KinematicPath::push(const Eigen::Vector3d& position, const Eigen::Quaterniond& attitude,
                         MotionMode m, int kicks, double water_speed) {
  // Keep consecutive quaternions in one hemisphere so differences are small rotations.
  Eigen::Quaterniond q = attitude;
  if (!device_to_enu.empty() && device_to_enu.back().dot(q) < 0.0) q.coeffs() *= -1.0;
  position_enu_m.push_back(position);
  device_to_enu.push_back(q);
  mode.push_back(m);
  kick_count.push_back(kicks);
  water_speed_mps.push_back(water_speed);
}

namespace {

// Derivatives at node k by central differences (one-sided at the ends).
Eigen::Vector3d velocity_at_node(const KinematicPath& path, std::size_t k) {
  const std::size_t lo = k == 0 ? 0 : k - 1;
  const std::size_t hi = std::min(k + 1, path.size() - 1);
  return (path.position_enu_m[hi] - path.position_enu_m[lo]) /
         (path.step_s * static_cast<double>(hi - lo));
}

Eigen::Vector3d accel_at_node(const KinematicPath& path, std::size_t k) {
  const std::size_t mid = std::clamp<std::size_t>(k, 1, path.size() - 2);
  return (path.position_enu_m[mid + 1] - 2.0 * path.position_enu_m[mid] +
          path.position_enu_m[mid - 1]) /
         (path.step_s * path.step_s);
}

Eigen::Vector3d body_rate_at_node(const KinematicPath& path, std::size_t k) {
  const std::size_t lo = k == 0 ? 0 : k - 1;
  const std::size_t hi = std::min(k + 1, path.size() - 1);
  const Eigen::Quaterniond delta = path.device_to_enu[lo].conjugate() * path.device_to_enu[hi];
  return log_rotation(delta) / (path.step_s * static_cast<double>(hi - lo));
}

}  // namespace

TruthState truth_at(const KinematicPath& path, double t_s) {
  const double span = path.duration_s();
  const double clamped = std::clamp(t_s, 0.0, span);
  const double position = clamped / path.step_s;
  const std::size_t k = std::min(static_cast<std::size_t>(position), path.size() - 2);
  const double w = position - static_cast<double>(k);
  TruthState state;
  state.t_s = t_s;
  state.position_enu_m = (1 - w) * path.position_enu_m[k] + w * path.position_enu_m[k + 1];
  state.velocity_enu_mps = (1 - w) * velocity_at_node(path, k) + w * velocity_at_node(path, k + 1);
  state.accel_enu_mps2 = (1 - w) * accel_at_node(path, k) + w * accel_at_node(path, k + 1);
  state.device_to_enu = path.device_to_enu[k].slerp(w, path.device_to_enu[k + 1]).normalized();
  state.body_rate_radps = (1 - w) * body_rate_at_node(path, k) + w * body_rate_at_node(path, k + 1);
  const std::size_t nearest = w < 0.5 ? k : k + 1;
  state.mode = path.mode[nearest];
  state.kick_count = path.kick_count[nearest];
  state.water_speed_mps = (1 - w) * path.water_speed_mps[k] + w * path.water_speed_mps[k + 1];
  return state;
}

}  // namespace divenav
