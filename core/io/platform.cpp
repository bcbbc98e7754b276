#include "io/platform.hpp"

#include <stdexcept>

namespace divenav {

Platform platform_from_string(const std::string& name) {
  if (name == "diver") return Platform::diver;
  if (name == "foot") return Platform::foot;
  if (name == "vehicle") return Platform::vehicle;
  throw std::invalid_argument("unknown platform '" + name + "' (known: diver, foot, vehicle)");
}

std::string to_string(Platform platform) {
  switch (platform) {
    case Platform::diver:
      return "diver";
    case Platform::foot:
      return "foot";
    case Platform::vehicle:
      return "vehicle";
  }
  return "diver";
}

}  // namespace divenav
