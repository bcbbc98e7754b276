#include "position/strapdown_integrator.hpp"

#include <stdexcept>
#include <string>

#include "geo/earth_model.hpp"
#include "io/sensor_log.hpp"
#include "math/rotation.hpp"

namespace divenav {
namespace {

void check_series(const std::vector<double>& t_s, std::size_t other_size, const char* what) {
  if (other_size != t_s.size()) {
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(other_size) +
                                " samples, time has " + std::to_string(t_s.size()));
  }
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    if (!(t_s[i] >= t_s[i - 1])) {
      throw std::invalid_argument("time goes backwards at sample " + std::to_string(i));
    }
  }
}

}  // namespace

StrapdownTrack integrate_strapdown(const std::vector<double>& t_s,
                                   const std::vector<Eigen::Quaterniond>& device_to_enu,
                                   const std::vector<Eigen::Vector3d>& specific_force_mps2,
                                   const Eigen::Vector3d& initial_velocity_mps,
                                   const Eigen::Vector3d& initial_position_m,
                                   const StrapdownSettings& settings) {
  check_series(t_s, device_to_enu.size(), "attitude");
  check_series(t_s, specific_force_mps2.size(), "specific force");
  StrapdownTrack track;
  if (t_s.empty()) return track;
  if (is_missing(specific_force_mps2[0])) {
    throw std::invalid_argument("the first sample has no specific force");
  }
  const Eigen::Vector3d gravity_mps2(0.0, 0.0,
                                     normal_gravity_mps2(settings.latitude_deg, settings.height_m));
  Eigen::Vector3d force = specific_force_mps2[0];
  // Seed eq. 2 in our convention: U' = C f − g ẑ.
  auto world_acceleration = [&](std::size_t i) -> Eigen::Vector3d {
    if (!is_missing(specific_force_mps2[i])) force = specific_force_mps2[i];
    return device_to_enu[i] * force - gravity_mps2;
  };
  KinematicIntegrator integrator(settings.scheme, initial_position_m, initial_velocity_mps,
                                 world_acceleration(0));
  track.t_s = t_s;
  track.position_m.reserve(t_s.size());
  track.velocity_mps.reserve(t_s.size());
  track.position_m.push_back(initial_position_m);
  track.velocity_mps.push_back(initial_velocity_mps);
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    integrator.step(t_s[i] - t_s[i - 1], world_acceleration(i));
    track.position_m.push_back(integrator.position_m());
    track.velocity_mps.push_back(integrator.velocity_mps());
  }
  return track;
}

}  // namespace divenav
