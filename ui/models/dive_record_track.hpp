#pragma once
// A dive of a dive computer's or scooter's file as the window shows it when the file has no IMU
// rows to dead-reckon: the device's own route when it keeps one (Suunto DiveRoute, a scooter
// console; route_track), else the depth profile at the entry point. Qt-free, for the load job.
#include <cstddef>
#include <string>
#include <vector>

#include "formats/dive_file.hpp"
#include "track/track.hpp"

namespace divenav::ui {

// InputError when the dive holds neither samples nor a route. What the track cannot show is
// added to `notes` (the window lists them).
[[nodiscard]] Track dive_record_track(const DiveRecord& dive, std::vector<std::string>& notes);

// One line naming a dive for the "pick the dive" choice, e.g.
// "2: 2024-05-01 09:00 UTC · 10.0 min · 12.5 m · Reef · Shearwater Perdix".
[[nodiscard]] std::string dive_label(const DiveRecord& dive, std::size_t number);

}  // namespace divenav::ui
