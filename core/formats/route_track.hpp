#pragma once
// A device's own route (Suunto DiveRoute, a scooter console) as a DiveNav track, so it can be
// exported and shown beside DiveNav's reconstruction. The route's drift is corrected by the
// dive's fixes (entry, GPS fixes during or after the dive, a scooter's re-fix jumps), and each
// point carries the covariance of that correction (position/route_drift.hpp). Georeferenced at
// the entry fix when there is one, else at the corrected start; without a geographic fix the
// track stays in metres from the route's start.
#include <string>
#include <vector>

#include "formats/dive_file.hpp"
#include "position/route_drift.hpp"
#include "track/track.hpp"

namespace divenav {

struct RouteTrack {
  Track track;
  RouteDriftResult drift;  // q used, the closure, the fixes used and the notes
};

[[nodiscard]] RouteTrack corrected_route_track(const DiveRecord& dive,
                                               const RouteDriftPrior& prior = {});

// The track alone (what export and the window draw).
[[nodiscard]] Track route_track(const DiveRecord& dive);

}  // namespace divenav
