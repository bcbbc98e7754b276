// A device's own route as a track: placed at the entry fix, or matched at its end to the first
// GPS fix after surfacing; the real Suunto route read as such.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/dive_file_reader.hpp"
#include "formats/route_track.hpp"
#include "geo/georeference.hpp"
#include "support/test_paths.hpp"

namespace divenav {
namespace {

DiveRecord square_route() {
  DiveRecord dive;
  for (int i = 0; i <= 40; ++i) dive.route.push_back({1.0 * i, 0.5 * i, 0.25 * i, 5.0, 27.0, 0.5});
  return dive;
}

TEST(RouteTrack, PlacedAtTheEntryFix) {
  DiveRecord dive = square_route();
  dive.fixes.push_back({0.0, 10.0, 20.0, FixKind::entry});
  const Track track = route_track(dive);
  ASSERT_EQ(track.size(), 41u);
  ASSERT_TRUE(track.origin.has_value());
  EXPECT_DOUBLE_EQ(track.origin->lat_deg, 10.0);
  EXPECT_DOUBLE_EQ(track.position_enu_m[40].x(), 10.0);  // east
  EXPECT_DOUBLE_EQ(track.position_enu_m[40].y(), 20.0);  // north
  EXPECT_DOUBLE_EQ(track.depth_m[3], 5.0);
  EXPECT_DOUBLE_EQ(track.heading_deg[3], 27.0);
  EXPECT_TRUE(track.cov_en_m2[3].hasNaN());  // the device gives no uncertainty
}

TEST(RouteTrack, WithoutEntryTheRouteEndMeetsTheFirstFixAfterSurfacing) {
  DiveRecord dive = square_route();
  dive.fixes.push_back({30.0, 9.0, 19.0, FixKind::gps});  // during the route: not the surfacing
  dive.fixes.push_back({45.0, 10.0, 20.0, FixKind::gps});
  const Track track = route_track(dive);
  ASSERT_TRUE(track.origin.has_value());
  const Georeference georeference(track.origin->lat_deg, track.origin->lon_deg);
  const LatLon end =
      georeference.to_lat_lon(track.position_enu_m[40].x(), track.position_enu_m[40].y());
  EXPECT_NEAR(end.lat_deg, 10.0, 1e-9);
  EXPECT_NEAR(end.lon_deg, 20.0, 1e-9);
  EXPECT_FALSE(route_track(square_route()).origin.has_value());  // no fix: metres only
}

TEST(RouteTrack, RealSuuntoRouteEndsNearTheFirstGpsFix) {
  DIVENAV_REQUIRE_SHARED(path, "formats/subsurface/suunto_nautic_sidemount.json");
  const DiveRecord dive = read_dive_file(path).dives.at(0);
  const Track track = route_track(dive);
  ASSERT_EQ(track.size(), 2024u);
  ASSERT_TRUE(track.origin.has_value());
  EXPECT_NEAR(track.origin->lat_deg, 48.332115, 1e-5);  // DiveRouteOrigin
  // The route's last point lies about 12 m north of the origin (Y = 12.36 m).
  EXPECT_NEAR(track.position_enu_m.back().y(), 12.36, 0.01);
}

}  // namespace
}  // namespace divenav
