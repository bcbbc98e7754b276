// Dive-log and map exports read back: Subsurface XML and UDDF by DiveNav's own readers (site,
// entry/exit, depth profile, heading as bearing), GPX's TrackPointExtension depth, KML ellipses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>

#include "export/track_export.hpp"
#include "formats/subsurface_xml.hpp"
#include "formats/uddf.hpp"
#include "formats/utc_time.hpp"

namespace divenav {
namespace {

// 120 s at 1 Hz heading east at 0.5 m/s down to 12 m and back, 14 °C, heading 90°.
Track east_track() {
  Track track;
  track.resize(121);
  for (std::size_t i = 0; i < track.size(); ++i) {
    const double t = static_cast<double>(i);
    track.t_s[i] = t;
    track.depth_m[i] = 12.0 * std::sin(std::numbers::pi * t / 120.0);
    track.position_enu_m[i] = {0.5 * t, 0.0, -track.depth_m[i]};
    track.cov_en_m2[i] = Eigen::Vector2d(4.0 + t, 1.0).asDiagonal();
    track.heading_deg[i] = 90.0;
    track.temp_c[i] = 14.0;
  }
  track.origin = LatLon{43.2951, 5.3475};
  return track;
}

// Metres per degree of longitude on WGS84 at latitude φ: N cos φ π/180, N the prime-vertical
// radius.
double metres_per_degree_lon(double lat_deg) {
  const double phi = lat_deg * std::numbers::pi / 180.0;
  const double n = 6378137.0 / std::sqrt(1.0 - 0.00669437999014 * std::sin(phi) * std::sin(phi));
  return n * std::cos(phi) * std::numbers::pi / 180.0;
}

TrackExportSettings every_10s() {
  TrackExportSettings settings;
  settings.every_s = 10.0;
  settings.name = "Calanque";
  settings.start_utc_s = *parse_iso8601_utc("2025-07-01T08:30:00Z");
  return settings;
}

TEST(DiveLogExport, SubsurfaceXmlReadsBackWithSiteEntryExitAndBearing) {
  const std::string xml = format_track(east_track(), TrackFormat::ssrf, every_10s());
  const DiveFile file = parse_subsurface_xml(xml, "export.ssrf");
  ASSERT_EQ(file.dives.size(), 1u);
  const DiveRecord& dive = file.dives[0];
  EXPECT_EQ(dive.samples.size(), 13u);
  EXPECT_NEAR(dive.max_depth_m(), 12.0, 0.005);
  EXPECT_DOUBLE_EQ(dive.duration_s(), 120.0);
  EXPECT_DOUBLE_EQ(dive.samples[4].bearing_deg, 90.0);
  EXPECT_DOUBLE_EQ(dive.samples[4].temp_c, 14.0);
  EXPECT_EQ(dive.site, "Calanque");
  EXPECT_EQ(format_iso8601_utc(*dive.start_utc_s), "2025-07-01T08:30:00Z");
  ASSERT_EQ(dive.fixes.size(), 3u);  // GPS1, GPS2, site
  EXPECT_EQ(dive.fixes[0].kind, FixKind::entry);
  EXPECT_NEAR(dive.fixes[0].lat_deg, 43.2951, 1e-6);
  EXPECT_EQ(dive.fixes[1].kind, FixKind::exit);
  // 60 m east of the entry (written to 6 decimals, ±0.05 m).
  EXPECT_NEAR((dive.fixes[1].lon_deg - 5.3475) * metres_per_degree_lon(43.2951), 60.0, 0.05);
  EXPECT_NEAR(dive.fixes[1].lat_deg, 43.2951, 1e-6);
}

TEST(DiveLogExport, UddfReadsBackWithSiteProfileAndHeading) {
  const std::string xml = format_track(east_track(), TrackFormat::uddf, every_10s());
  const DiveFile file = parse_uddf(xml, "export.uddf");
  ASSERT_EQ(file.dives.size(), 1u);
  const DiveRecord& dive = file.dives[0];
  EXPECT_EQ(dive.samples.size(), 13u);
  EXPECT_NEAR(dive.max_depth_m(), 12.0, 0.005);
  EXPECT_DOUBLE_EQ(*dive.declared_duration_s, 120.0);
  EXPECT_NEAR(dive.samples[3].temp_c, 14.0, 1e-9);  // written in kelvin
  EXPECT_DOUBLE_EQ(dive.samples[3].bearing_deg, 90.0);
  EXPECT_EQ(dive.site, "Calanque");
  ASSERT_EQ(dive.fixes.size(), 3u);  // site, entry, exit
  EXPECT_EQ(dive.fixes[0].kind, FixKind::site);
  EXPECT_NEAR(dive.fixes[0].lon_deg, 5.3475, 1e-6);
  EXPECT_FALSE(dive.start_is_local);
}

// Issue 11's UDDF export had no entry or exit: both are sites with <geography> now, read back
// by our own reader as the dive's entry (t = 0) and exit (at the end of the profile).
TEST(DiveLogExport, UddfCarriesTheEntryAndTheReconstructedExit) {
  const DiveFile file =
      parse_uddf(format_track(east_track(), TrackFormat::uddf, every_10s()), "export.uddf");
  const DiveRecord& dive = file.dives.at(0);
  ASSERT_EQ(dive.fixes.size(), 3u);
  EXPECT_EQ(dive.fixes[1].kind, FixKind::entry);
  EXPECT_DOUBLE_EQ(dive.fixes[1].t_s, 0.0);
  EXPECT_NEAR(dive.fixes[1].lat_deg, 43.2951, 1e-6);
  EXPECT_NEAR(dive.fixes[1].lon_deg, 5.3475, 1e-6);
  const DiveFix& exit = dive.fixes[2];
  EXPECT_EQ(exit.kind, FixKind::exit);
  EXPECT_DOUBLE_EQ(exit.t_s, 120.0);
  // 60 m east of the entry (written to 6 decimals, ±0.05 m), on the same latitude.
  EXPECT_NEAR((exit.lon_deg - 5.3475) * metres_per_degree_lon(43.2951), 60.0, 0.05);
  EXPECT_NEAR(exit.lat_deg, 43.2951, 1e-6);
  // Without an origin there is no position to write: no site, no entry, no exit.
  Track unplaced = east_track();
  unplaced.origin.reset();
  EXPECT_TRUE(parse_uddf(format_track(unplaced, TrackFormat::uddf, every_10s()), "x.uddf")
                  .dives.at(0)
                  .fixes.empty());
}

TEST(DiveLogExport, WithoutAnOriginTheDiveLogsKeepTheProfileAndNoPosition) {
  Track track = east_track();
  track.origin.reset();
  const DiveFile file =
      parse_subsurface_xml(format_track(track, TrackFormat::ssrf, every_10s()), "x.ssrf");
  EXPECT_TRUE(file.dives.at(0).fixes.empty());
  EXPECT_EQ(file.dives[0].samples.size(), 13u);
}

TEST(DiveLogExport, GpxCarriesDepthTimeAndCourseInTheGarminExtension) {
  const std::string gpx = format_track(east_track(), TrackFormat::gpx, every_10s());
  EXPECT_NE(gpx.find("xmlns:gpxtpx=\"http://www.garmin.com/xmlschemas/TrackPointExtension/v2\""),
            std::string::npos);
  const std::regex point(
      R"re(<ele>(-?[0-9.]+)</ele><time>([^<]+)</time><extensions><gpxtpx:TrackPointExtension><gpxtpx:wtemp>14.0</gpxtpx:wtemp><gpxtpx:depth>([0-9.]+)</gpxtpx:depth><gpxtpx:course>90.0</gpxtpx:course>)re");
  std::vector<std::smatch> points;
  for (auto it = std::sregex_iterator(gpx.begin(), gpx.end(), point); it != std::sregex_iterator();
       ++it)
    points.push_back(*it);
  ASSERT_EQ(points.size(), 13u);
  EXPECT_EQ(points[6][2].str(), "2025-07-01T08:31:00.000Z");
  EXPECT_DOUBLE_EQ(std::stod(points[6][3]), 12.0);
  EXPECT_DOUBLE_EQ(std::stod(points[6][1]), -12.0);
}

TEST(DiveLogExport, KmlHasTheEllipsesAsClosedPolygons) {
  TrackExportSettings settings = every_10s();
  settings.ellipse_every_s = 30.0;
  const std::string kml = format_track(east_track(), TrackFormat::kml, settings);
  std::size_t polygons = 0;
  for (std::size_t at = kml.find("<Polygon>"); at != std::string::npos;
       at = kml.find("<Polygon>", at + 1))
    ++polygons;
  EXPECT_EQ(polygons, 5u);  // t = 0, 30, 60, 90, 120
  // The first ring at t = 0: semi-major sqrt(5.991 × 4) = 4.90 m east-west around the origin.
  const std::size_t ring = kml.find("<coordinates>", kml.find("<Polygon>"));
  std::istringstream block(kml.substr(ring + 13, kml.find("</coordinates>", ring) - ring - 13));
  std::vector<std::string> points;
  for (std::string p; block >> p;) points.push_back(p);
  ASSERT_EQ(points.size(), 37u);
  EXPECT_EQ(points.front(), points.back());
  const double lon0 = std::stod(points[0].substr(0, points[0].find(',')));
  const double metres = (lon0 - 5.3475) * metres_per_degree_lon(43.2951);
  EXPECT_NEAR(std::abs(metres), std::sqrt(5.991 * 4.0), 0.01);
}

}  // namespace
}  // namespace divenav
