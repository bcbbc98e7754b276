#pragma once
// What carries the device: a diver (fin kicks, the default), a foot (a pedestrian's shoe-mounted
// IMU) or a vehicle (the seed's skateboard). It decides the position method of `divenav process`
// and what the motion-mode words mean (§3 of the seed: on land, pushes of a board are kicks and
// rolling is a glide).
#include <string>

namespace divenav {

enum class Platform { diver, foot, vehicle };

// "diver", "foot", "vehicle"; std::invalid_argument naming the known words otherwise.
[[nodiscard]] Platform platform_from_string(const std::string& name);
[[nodiscard]] std::string to_string(Platform platform);

}  // namespace divenav
