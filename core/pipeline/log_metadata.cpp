#include "pipeline/log_metadata.hpp"

#include <sstream>

#include "io/input_error.hpp"

namespace divenav {

std::optional<Eigen::Vector3d> metadata_vector(const SensorLog& log, const std::string& key) {
  const auto text = log.meta(key);
  if (!text) return std::nullopt;
  std::istringstream in(*text);
  Eigen::Vector3d v;
  if (!(in >> v.x() >> v.y() >> v.z())) {
    throw InputError(log.source, 0, 0,
                     "metadata '" + key + "' needs three numbers, got '" + *text + "'");
  }
  return v;
}

std::optional<Eigen::Quaterniond> metadata_quaternion(const SensorLog& log,
                                                      const std::string& key) {
  const auto text = log.meta(key);
  if (!text) return std::nullopt;
  std::istringstream in(*text);
  double w = 0, x = 0, y = 0, z = 0;
  if (!(in >> w >> x >> y >> z)) {
    throw InputError(log.source, 0, 0, "metadata '" + key + "' needs four numbers qw qx qy qz");
  }
  return Eigen::Quaterniond(w, x, y, z).normalized();
}

std::optional<double> metadata_number(const SensorLog& log, const std::string& key) {
  const auto text = log.meta(key);
  if (!text) return std::nullopt;
  std::istringstream in(*text);
  double value = 0.0;
  if (!(in >> value)) {
    throw InputError(log.source, 0, 0,
                     "metadata '" + key + "' needs a number, got '" + *text + "'");
  }
  return value;
}

}  // namespace divenav
