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
  EXPECT_NEAR(track.origin->lat_deg, 10.0, 1e-9);
  EXPECT_NEAR(track.position_enu_m[40].x(), 10.0, 1e-6);  // east
  EXPECT_NEAR(track.position_enu_m[40].y(), 20.0, 1e-6);  // north
  EXPECT_DOUBLE_EQ(track.depth_m[3], 5.0);
  EXPECT_DOUBLE_EQ(track.heading_deg[3], 27.0);
  // The entry fix's 3 m at the start, growing with the route's drift (route_drift.hpp).
  EXPECT_NEAR(track.cov_en_m2[0].trace(), 18.0, 0.01);
  EXPECT_GT(track.cov_en_m2[40].trace(), track.cov_en_m2[0].trace() + 1.0);
}

TEST(RouteTrack, WithoutEntryTheRouteEndMeetsTheFixAfterSurfacing) {
  DiveRecord dive = square_route();
  dive.fixes.push_back({40.0, 10.0, 20.0, FixKind::gps});  // at the route's end
  const Track track = route_track(dive);
  ASSERT_TRUE(track.origin.has_value());
  const Georeference georeference(track.origin->lat_deg, track.origin->lon_deg);
  const LatLon end =
      georeference.to_lat_lon(track.position_enu_m[40].x(), track.position_enu_m[40].y());
  EXPECT_NEAR(end.lat_deg, 10.0, 1e-8);
  EXPECT_NEAR(end.lon_deg, 20.0, 1e-8);
  EXPECT_FALSE(route_track(square_route()).origin.has_value());  // no fix: metres only
}

TEST(RouteTrack, RealSuuntoRouteEndsNearTheFirstGpsFix) {
  DIVENAV_REQUIRE_SHARED(path, "formats/subsurface/suunto_nautic_sidemount.json");
  const DiveRecord dive = read_dive_file(path).dives.at(0);
  const Track track = route_track(dive);
  ASSERT_EQ(track.size(), 2024u);
  ASSERT_TRUE(track.origin.has_value());
  // DiveRouteOrigin, moved by the correction within the entry fix's 3 m (1e-5 deg = 1.1 m)
  EXPECT_NEAR(track.origin->lat_deg, 48.332115, 4e-5);
  // The route's last point lies 12.36 m north of the origin; the 16 GPS fixes taken 85-180 s
  // after surfacing move it to within a few metres of where they put the diver.
  const RouteTrack corrected = corrected_route_track(dive);
  EXPECT_EQ(corrected.drift.fixes_used, 17) << corrected.drift.notes.size();  // entry + 16 GPS
  EXPECT_LT(corrected.drift.closure_m, 30.0);
  const Georeference at_origin(track.origin->lat_deg, track.origin->lon_deg);
  Eigen::Vector2d fixes_mean_m = Eigen::Vector2d::Zero();
  int fixes = 0;
  for (const DiveFix& fix : dive.fixes) {
    if (fix.kind != FixKind::gps) continue;
    fixes_mean_m += at_origin.to_enu_m(fix.lat_deg, fix.lon_deg).head<2>();
    ++fixes;
  }
  fixes_mean_m /= fixes;
  EXPECT_LT((track.position_enu_m.back().head<2>() - fixes_mean_m).norm(), 10.0);
  const ErrorEllipse end = ellipse_95(track.cov_en_m2.back());
  EXPECT_GT(end.semi_major_m, 2.0);
  EXPECT_LT(end.semi_major_m, 40.0);
}

}  // namespace
}  // namespace divenav
