#pragma once
// The seed's test motion (§4.1 and §4.3.4, Figures 9-10): a device going round a horizontal
// circle of radius r at rate ω, its +x axis pointing outward, so the body sees a constant
// centripetal acceleration (−rω², 0, 0) and a constant rate (0, 0, ω). In normalised units
// (r = 1 m, ω = 1 rad/s) this is X(0) = (1,0,0), U(0) = (0,1,0), ω = (0,0,1), a = (−1,0,0).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace divenav {

struct CircularMotion {
  double radius_m = 1.0;
  double rate_radps = 1.0;

  [[nodiscard]] Eigen::Vector3d position_m(double t_s) const;
  [[nodiscard]] Eigen::Vector3d velocity_mps(double t_s) const;
  [[nodiscard]] Eigen::Quaterniond device_to_enu(double t_s) const;
  // What a perfect accelerometer reads: centripetal acceleration plus +g on the up axis.
  [[nodiscard]] Eigen::Vector3d specific_force_mps2(double gravity_mps2) const;
  [[nodiscard]] Eigen::Vector3d gyro_radps() const { return {0.0, 0.0, rate_radps}; }
};

// Perfect sensor samples of the motion at t = 0, h, 2h, ... up to `duration_s`.
struct CircleSamples {
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> specific_force_mps2;
  std::vector<Eigen::Vector3d> gyro_radps;
};
[[nodiscard]] CircleSamples sample_circle(const CircularMotion& motion, double step_s,
                                          double duration_s, double gravity_mps2);

}  // namespace divenav
