#include "models/dive_record_track.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "formats/route_track.hpp"
#include "formats/utc_time.hpp"
#include "io/input_error.hpp"

namespace divenav::ui {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Where the diver went in: the entry fix, else the first GPS fix, else the site's position.
std::optional<LatLon> entry_point(const DiveRecord& dive) {
  for (const FixKind kind : {FixKind::entry, FixKind::gps, FixKind::site}) {
    for (const DiveFix& fix : dive.fixes) {
      if (fix.kind == kind) return LatLon{fix.lat_deg, fix.lon_deg};
    }
  }
  return std::nullopt;
}

// The profile at one point: a dive computer knows depth (and maybe bearing), not position.
Track depth_only_track(const DiveRecord& dive) {
  Track track;
  track.resize(dive.samples.size());
  for (std::size_t i = 0; i < dive.samples.size(); ++i) {
    const DiveSample& s = dive.samples[i];
    track.t_s[i] = s.t_s;
    track.position_enu_m[i] = {0.0, 0.0, -s.depth_m};
    track.depth_m[i] = s.depth_m;
    track.heading_deg[i] = s.bearing_deg;
    track.heading_sigma_deg[i] = kNaN;
    track.speed_mps[i] = kNaN;
    track.cov_en_m2[i] = Eigen::Matrix2d::Constant(kNaN);
    track.temp_c[i] = s.temp_c;
  }
  track.origin = entry_point(dive);
  return track;
}

}  // namespace

Track dive_record_track(const DiveRecord& dive, std::vector<std::string>& notes) {
  if (!dive.route.empty()) {
    // The device's own route, its drift corrected by the dive's fixes (route_drift.hpp), with
    // the covariance of that correction.
    RouteTrack route = corrected_route_track(dive);
    notes.push_back("the device's own route (no IMU rows to reconstruct), corrected by " +
                    std::to_string(route.drift.fixes_used) + " fix(es)");
    for (std::string& note : route.drift.notes) notes.push_back(std::move(note));
    if (!route.track.origin)
      notes.push_back("no fix places the route: positions are metres from its start");
    return std::move(route.track);
  }
  if (dive.samples.empty()) {
    throw InputError(dive.computer.empty() ? std::string("dive") : dive.computer, 0, 0,
                     "the dive holds neither depth samples nor a route: nothing to show");
  }
  notes.push_back(
      "a dive computer's profile without a route or IMU rows: depth over time at the entry point "
      "only (process it with an IMU log for a track)");
  return depth_only_track(dive);
}

std::string dive_label(const DiveRecord& dive, std::size_t number) {
  std::string label = std::to_string(number) + ":";
  if (dive.start_utc_s) {
    // "YYYY-MM-DDTHH:MM:SSZ" -> "YYYY-MM-DD HH:MM"
    const std::string iso = format_iso8601_utc(*dive.start_utc_s);
    label +=
        " " + iso.substr(0, 10) + " " + iso.substr(11, 5) + (dive.start_is_local ? "" : " UTC");
  }
  char figures[64];
  std::snprintf(figures, sizeof figures, " · %.1f min", dive.duration_s() / 60.0);
  label += figures;
  const double max_depth_m = dive.max_depth_m();
  if (!std::isnan(max_depth_m)) {
    std::snprintf(figures, sizeof figures, " · %.1f m", max_depth_m);
    label += figures;
  }
  if (!dive.site.empty()) label += " · " + dive.site;
  if (!dive.computer.empty()) label += " · " + dive.computer;
  if (!dive.route.empty()) label += " · route";
  return label;
}

}  // namespace divenav::ui
