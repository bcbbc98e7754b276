#pragma once
// A device's own route (Suunto DiveRoute, a scooter console) as a DiveNav track, so it can be
// exported and shown beside DiveNav's reconstruction. Georeferenced at the dive's entry fix when
// there is one, else at the first GPS fix after the route ends, matched to the route's last
// point (the diver surfaced there); without either the track stays in metres. The route's own
// drift is not corrected here and it carries no covariance (NaN): the device gives none.
#include "formats/dive_file.hpp"
#include "track/track.hpp"

namespace divenav {

[[nodiscard]] Track route_track(const DiveRecord& dive);

}  // namespace divenav
