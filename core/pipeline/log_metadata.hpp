#pragma once
// Numbers a log's `# key: value` metadata may carry for the pipeline: the seed's experiments
// record their initial state (initial_attitude_q, initial_velocity_enu_mps,
// initial_position_enu_m). A malformed value is an InputError naming the log and the key.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "io/sensor_log.hpp"

namespace divenav {

// Three numbers "x y z"; nullopt when the key is absent.
[[nodiscard]] std::optional<Eigen::Vector3d> metadata_vector(const SensorLog& log,
                                                             const std::string& key);
// Four numbers "qw qx qy qz", normalised; nullopt when the key is absent.
[[nodiscard]] std::optional<Eigen::Quaterniond> metadata_quaternion(const SensorLog& log,
                                                                    const std::string& key);
// One number; nullopt when the key is absent.
[[nodiscard]] std::optional<double> metadata_number(const SensorLog& log, const std::string& key);

}  // namespace divenav
