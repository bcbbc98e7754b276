#include "formats/route_track.hpp"

#include <cmath>
#include <limits>

#include "geo/georeference.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::optional<LatLon> route_origin(const DiveRecord& dive) {
  for (const DiveFix& fix : dive.fixes) {
    if (fix.kind == FixKind::entry) return LatLon{fix.lat_deg, fix.lon_deg};
  }
  const RoutePoint& last = dive.route.back();
  for (const DiveFix& fix : dive.fixes) {
    if (fix.kind != FixKind::gps || !(fix.t_s >= last.t_s)) continue;
    // The surfacing point is at (east, north) of the route's origin: step back from the fix.
    const Georeference at_fix(fix.lat_deg, fix.lon_deg);
    return at_fix.to_lat_lon(-last.east_m, -last.north_m, 0.0);
  }
  return std::nullopt;
}

}  // namespace

Track route_track(const DiveRecord& dive) {
  Track track;
  if (dive.route.empty()) return track;
  track.resize(dive.route.size());
  for (std::size_t i = 0; i < dive.route.size(); ++i) {
    const RoutePoint& p = dive.route[i];
    track.t_s[i] = p.t_s;
    track.position_enu_m[i] = {p.east_m, p.north_m, -p.depth_m};
    track.depth_m[i] = p.depth_m;
    track.heading_deg[i] = p.course_deg;
    track.heading_sigma_deg[i] = kNaN;
    track.speed_mps[i] = p.speed_mps;
    track.cov_en_m2[i] = Eigen::Matrix2d::Constant(kNaN);
    track.temp_c[i] = kNaN;
  }
  track.origin = route_origin(dive);
  return track;
}

}  // namespace divenav
