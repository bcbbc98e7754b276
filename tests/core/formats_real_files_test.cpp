// The dive-log readers on the real files of ../shared/data/formats: every figure asserted here is
// written in the file itself (its header, summary or the formats README), so the reader is
// checked against the device, not against itself.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "formats/dive_file_reader.hpp"
#include "formats/utc_time.hpp"
#include "support/test_paths.hpp"

namespace divenav {
namespace {

const DiveFix* first_fix(const DiveRecord& dive, FixKind kind) {
  for (const DiveFix& fix : dive.fixes) {
    if (fix.kind == kind) return &fix;
  }
  return nullptr;
}

std::size_t count_fixes(const DiveRecord& dive, FixKind kind) {
  std::size_t n = 0;
  for (const DiveFix& fix : dive.fixes) n += fix.kind == kind;
  return n;
}

TEST(FormatsRealFiles, SuuntoNauticJsonRouteOriginAndRadianFixes) {
  DIVENAV_REQUIRE_SHARED(path, "formats/subsurface/suunto_nautic_sidemount.json");
  const DiveFile file = read_dive_file(path);
  EXPECT_EQ(file.format, "suunto-json");
  ASSERT_EQ(file.dives.size(), 1u);
  const DiveRecord& dive = file.dives[0];
  // DiveEvents.DiveStatus true at 2025-12-27T15:56:17.760+01:00.
  ASSERT_TRUE(dive.start_utc_s.has_value());
  EXPECT_EQ(format_iso8601_utc(*dive.start_utc_s, true), "2025-12-27T14:56:17.760Z");
  // The file's own DiveRouteDistance (226.36 m) is the 3-D length of its DiveRoute.
  EXPECT_EQ(dive.route.size(), 2024u);
  EXPECT_NEAR(dive.route_length_m(), 226.36, 0.5);
  // DiveRouteOrigin in degrees; the 16 GPS samples in radians, all after surfacing.
  const DiveFix* origin = first_fix(dive, FixKind::entry);
  ASSERT_NE(origin, nullptr);
  EXPECT_NEAR(origin->lat_deg, 48.332115, 1e-5);
  EXPECT_NEAR(origin->lon_deg, 7.777142, 1e-5);
  ASSERT_EQ(count_fixes(dive, FixKind::gps), 16u);
  const DiveFix* gps = first_fix(dive, FixKind::gps);
  EXPECT_NEAR(gps->lat_deg, 0.8435563162023885 * 180.0 / std::numbers::pi, 1e-9);
  EXPECT_NEAR(gps->lat_deg, origin->lat_deg, 0.001);  // radians read as radians: same place
  EXPECT_GT(gps->t_s, dive.route.back().t_s);
  // Header Depth.Max 21.24 m; the 10-s depth samples peak a little lower.
  ASSERT_TRUE(dive.declared_max_depth_m.has_value());
  EXPECT_DOUBLE_EQ(*dive.declared_max_depth_m, 21.24);
  EXPECT_NEAR(dive.max_depth_m(), 21.14, 1e-9);
  EXPECT_LE(dive.max_depth_m(), *dive.declared_max_depth_m);
  // Temperature in kelvin: 282.99 K before the first depth sample... carried to it.
  EXPECT_NEAR(dive.samples[1].temp_c, 282.99 - 273.15, 0.2);
}

TEST(FormatsRealFiles, SuuntoEonCoreJsonWithoutRouteOrFixes) {
  DIVENAV_REQUIRE_SHARED(path, "formats/subsurface/suunto_eon_core_nitrox.json");
  const DiveFile file = read_dive_file(path);
  ASSERT_EQ(file.dives.size(), 1u);
  const DiveRecord& dive = file.dives[0];
  EXPECT_TRUE(dive.route.empty());
  EXPECT_TRUE(dive.fixes.empty());
  // Events[].State "Dive Active" at 2024-10-06T02:33:51.530+02:00.
  EXPECT_EQ(format_iso8601_utc(*dive.start_utc_s, true), "2024-10-06T00:33:51.530Z");
  EXPECT_EQ(dive.samples.size(), 398u);
  EXPECT_NEAR(dive.max_depth_m(), *dive.declared_max_depth_m, 0.3);  // Header 22.65 m
}

TEST(FormatsRealFiles, GarminFitDepthTemperatureAndSessionPositions) {
  DIVENAV_REQUIRE_SHARED(path, "formats/subsurface/garmin_2023-08-17-08-51-59.fit");
  const DiveFile file = read_dive_file(path);
  EXPECT_EQ(file.format, "fit");
  ASSERT_GE(file.dives.size(), 1u);
  const DiveRecord& dive = file.dives[0];
  // The file name is the local start, 2023-08-17 08:51:59; the exit position (Marshall Islands,
  // UTC+12) puts it at 20:51:59 UTC the day before, which is what the FIT clock says.
  ASSERT_TRUE(dive.start_utc_s.has_value());
  EXPECT_EQ(format_iso8601_utc(*dive.start_utc_s), "2023-08-16T20:51:59Z");
  // A 51.8 m CCR dive: the records' deepest sample matches the dive_summary's max depth.
  ASSERT_TRUE(dive.declared_max_depth_m.has_value());
  EXPECT_NEAR(*dive.declared_max_depth_m, 51.8, 0.05);
  EXPECT_NEAR(dive.max_depth_m(), *dive.declared_max_depth_m, 0.05);
  EXPECT_GT(dive.samples.size(), 100u);
  ASSERT_TRUE(dive.declared_duration_s.has_value());
  EXPECT_NEAR(dive.duration_s(), *dive.declared_duration_s, 5.0);
  // Entry and exit positions close together (a shore or boat dive), both on the globe.
  const DiveFix* entry = first_fix(dive, FixKind::entry);
  const DiveFix* exit = first_fix(dive, FixKind::exit);
  ASSERT_TRUE(entry || exit) << "the session holds neither entry nor exit position";
  if (entry && exit) {
    EXPECT_LT(std::abs(entry->lat_deg - exit->lat_deg), 0.05);
  }
}

TEST(FormatsRealFiles, SubsurfaceV3SiteAndProfileOfTheSuuntoDive) {
  DIVENAV_REQUIRE_SHARED(path, "formats/subsurface/suunto_nautic_sidemount.xml");
  const DiveFile file = read_dive_file(path);
  EXPECT_EQ(file.format, "subsurface-xml");
  ASSERT_EQ(file.dives.size(), 1u);
  const DiveRecord& dive = file.dives[0];
  EXPECT_EQ(dive.computer, "Suunto Nautic");
  EXPECT_EQ(dive.samples.size(), 420u);
  const DiveFix* site = first_fix(dive, FixKind::site);
  ASSERT_NE(site, nullptr);
  EXPECT_DOUBLE_EQ(site->lat_deg, 48.332115);
  EXPECT_DOUBLE_EQ(site->lon_deg, 7.777142);
  EXPECT_TRUE(dive.route.empty());  // Subsurface dropped the DiveRoute
  EXPECT_DOUBLE_EQ(*dive.declared_max_depth_m, 21.24);
  EXPECT_DOUBLE_EQ(*dive.declared_duration_s, 31.0 * 60.0);
  EXPECT_EQ(format_iso8601_utc(*dive.start_utc_s), "2025-12-27T14:56:17Z");
  EXPECT_TRUE(dive.start_is_local);
  // Temperature repeated only when it changes: the second sample carries 9.84 °C forward.
  EXPECT_DOUBLE_EQ(dive.samples[1].temp_c, 9.84);
}

TEST(FormatsRealFiles, SubsurfaceBearingIsCarriedForward) {
  DIVENAV_REQUIRE_SHARED(path, "formats/subsurface/test34.xml");
  const DiveFile file = read_dive_file(path);
  ASSERT_EQ(file.dives.size(), 1u);
  const DiveRecord& dive = file.dives[0];
  ASSERT_EQ(dive.samples.size(), 138u);
  EXPECT_DOUBLE_EQ(dive.samples[0].bearing_deg, 340.0);
  EXPECT_DOUBLE_EQ(dive.samples[1].bearing_deg, 340.0);  // not repeated in the file
  EXPECT_DOUBLE_EQ(dive.samples[1].temp_c, 3.6);
  EXPECT_DOUBLE_EQ(dive.samples[2].temp_c, 2.0);
  EXPECT_DOUBLE_EQ(dive.samples[1].t_s, 4.0);
  EXPECT_NEAR(dive.max_depth_m(), 2.9, 1e-9);
}

TEST(FormatsRealFiles, SubsurfaceHeadingEvents) {
  DIVENAV_REQUIRE_SHARED(path, "formats/subsurface/test30.xml");
  const DiveRecord dive = read_dive_file(path).dives.at(0);
  std::vector<DiveEvent> headings;
  for (const DiveEvent& event : dive.events) {
    if (event.name == "heading") headings.push_back(event);
  }
  ASSERT_EQ(headings.size(), 2u);
  EXPECT_DOUBLE_EQ(headings[0].t_s, 35.0);
  EXPECT_EQ(headings[0].value, "110");
  EXPECT_DOUBLE_EQ(headings[1].t_s, 39.0 * 60.0);
  EXPECT_EQ(headings[1].value, "345");
  EXPECT_DOUBLE_EQ(dive.max_depth_m(), 25.0);
  EXPECT_DOUBLE_EQ(dive.duration_s(), 46.0 * 60.0 + 6.0);
  EXPECT_TRUE(dive.fixes.empty());
}

TEST(FormatsRealFiles, UddfWaypointsSiteAndPlaceholderDive) {
  DIVENAV_REQUIRE_SHARED(path, "formats/subsurface/test-apd-inspiration.uddf");
  const DiveFile file = read_dive_file(path);
  EXPECT_EQ(file.format, "uddf");
  ASSERT_EQ(file.dives.size(), 1u);  // "previous_dive" carries neither time nor samples
  const DiveRecord& dive = file.dives[0];
  EXPECT_EQ(dive.samples.size(), 695u);
  EXPECT_EQ(dive.site, "Northern Arch");
  const DiveFix* site = first_fix(dive, FixKind::site);
  ASSERT_NE(site, nullptr);
  EXPECT_DOUBLE_EQ(site->lat_deg, -35.4485);
  EXPECT_DOUBLE_EQ(site->lon_deg, 174.732);
  EXPECT_DOUBLE_EQ(*dive.declared_max_depth_m, 60.4);  // greatestdepth
  EXPECT_DOUBLE_EQ(dive.max_depth_m(), 60.2);          // the deepest 10-s waypoint
  EXPECT_DOUBLE_EQ(*dive.declared_duration_s, 6240.0);
  EXPECT_DOUBLE_EQ(dive.duration_s(), 6240.0);
  EXPECT_NEAR(dive.samples[0].temp_c, 290.0 - 273.15, 1e-9);  // kelvin
  EXPECT_EQ(format_iso8601_utc(*dive.start_utc_s), "2022-04-24T10:30:58Z");
}

TEST(FormatsRealFiles, SeacraftConsoleRoute) {
  DIVENAV_REQUIRE_SHARED(short_path, "formats/seacraft/seacraft_enc3_short.csv");
  DIVENAV_REQUIRE_SHARED(bench_path, "formats/seacraft/seacraft_enc3_bench.csv");
  const DiveRecord short_dive = read_dive_file(short_path).dives.at(0);
  EXPECT_EQ(short_dive.route.size(), 10u);
  EXPECT_DOUBLE_EQ(short_dive.duration_s(), 43.0);  // 16:16:07 to 16:16:50
  EXPECT_DOUBLE_EQ(short_dive.samples.back().bearing_deg, 320.3);
  const DiveFile bench = read_dive_file(bench_path);
  EXPECT_EQ(bench.format, "seacraft-csv");
  const DiveRecord& dive = bench.dives.at(0);
  EXPECT_EQ(dive.route.size(), 163u);
  EXPECT_EQ(format_iso8601_utc(*dive.start_utc_s), "2025-05-15T20:45:06Z");
  EXPECT_NEAR(dive.max_depth_m(), 309.600006, 1e-6);  // a bench test: Pos3Dz is not a real dive
}

}  // namespace
}  // namespace divenav
