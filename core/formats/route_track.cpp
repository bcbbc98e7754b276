#include "formats/route_track.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "geo/georeference.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<RoutePoint> route_until_its_end(const DiveRecord& dive) {
  const std::optional<double>& end = dive.route_end_s;
  std::vector<RoutePoint> route;
  for (const RoutePoint& p : dive.route) {
    if (!end || p.t_s <= *end || route.empty()) route.push_back(p);
  }
  return route;
}

// The geographic fixes in the frame of the first of them that is an entry fix (else the first),
// and a scooter's re-fix jumps as fixes relative to the route's start.
struct FixesInFrame {
  std::optional<LatLon> frame;
  std::vector<RouteFix> fixes;
};

FixesInFrame fixes_in_frame(const DiveRecord& dive, const std::vector<RoutePoint>& route) {
  FixesInFrame out;
  for (const DiveFix& fix : dive.fixes) {
    if (fix.kind == FixKind::entry) out.frame = LatLon{fix.lat_deg, fix.lon_deg};
  }
  for (const DiveFix& fix : dive.fixes) {
    if (!out.frame && fix.kind != FixKind::site) out.frame = LatLon{fix.lat_deg, fix.lon_deg};
  }
  if (out.frame) {
    const Georeference georeference(out.frame->lat_deg, out.frame->lon_deg);
    for (const DiveFix& fix : dive.fixes) {
      if (fix.kind == FixKind::site) continue;  // a catalogue position, not where the diver was
      // The entry fix is where the route starts, whatever clock time the file gives it.
      const double t_s = fix.kind == FixKind::entry ? route.front().t_s : fix.t_s;
      const Eigen::Vector3d enu = georeference.to_enu_m(fix.lat_deg, fix.lon_deg);
      out.fixes.push_back({t_s, enu.head<2>(), true});
    }
    return out;
  }
  // Without a geographic fix the frame is the route's start, and a re-fix jump is the drift
  // accumulated since then: true position = route + the jumps so far (dive_file.hpp).
  Eigen::Vector2d jumps_en_m = Eigen::Vector2d::Zero();
  for (const RouteRefix& refix : dive.route_refixes) {
    jumps_en_m += Eigen::Vector2d(refix.east_m, refix.north_m);
    for (const RoutePoint& point : route) {
      if (point.t_s < refix.t_s) continue;
      out.fixes.push_back(
          {refix.t_s, Eigen::Vector2d(point.east_m, point.north_m) + jumps_en_m, false});
      break;
    }
  }
  return out;
}

}  // namespace

RouteTrack corrected_route_track(const DiveRecord& dive, const RouteDriftPrior& prior) {
  RouteTrack out;
  if (dive.route.empty()) return out;
  const std::vector<RoutePoint> route = route_until_its_end(dive);
  std::vector<double> t_s(route.size());
  std::vector<Eigen::Vector2d> route_en_m(route.size());
  for (std::size_t i = 0; i < route.size(); ++i) {
    t_s[i] = route[i].t_s;
    route_en_m[i] = {route[i].east_m, route[i].north_m};
  }
  const FixesInFrame in_frame = fixes_in_frame(dive, route);
  out.drift = correct_route_drift(t_s, route_en_m, in_frame.fixes, prior);

  // The frame's origin moves to the corrected start, so `origin` is the estimated entry point.
  const Eigen::Vector2d start_en_m =
      in_frame.frame ? out.drift.en_m.front() : Eigen::Vector2d::Zero();
  Track& track = out.track;
  track.resize(route.size());
  for (std::size_t i = 0; i < route.size(); ++i) {
    const RoutePoint& p = route[i];
    const Eigen::Vector2d en_m = out.drift.en_m[i] - start_en_m;
    track.t_s[i] = p.t_s;
    track.position_enu_m[i] = {en_m.x(), en_m.y(), -p.depth_m};
    track.depth_m[i] = p.depth_m;
    track.heading_deg[i] = p.course_deg;
    track.heading_sigma_deg[i] = kNaN;
    track.speed_mps[i] = p.speed_mps;
    track.cov_en_m2[i] = out.drift.cov_m2[i];
    track.temp_c[i] = kNaN;
  }
  if (in_frame.frame) {
    const Georeference georeference(in_frame.frame->lat_deg, in_frame.frame->lon_deg);
    track.origin = georeference.to_lat_lon(start_en_m.x(), start_en_m.y());
  }
  return out;
}

Track route_track(const DiveRecord& dive) {
  return corrected_route_track(dive).track;
}

}  // namespace divenav
