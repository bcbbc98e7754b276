// summary.json read back gives what was written; bad files name the place of the error.
#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "pipeline/summary_reader.hpp"

namespace divenav {
namespace {

TEST(SummaryReader, RoundTripsEveryField) {
  DiveSummary s;
  s.source = "log.csv";
  s.platform = "diver";
  s.duration_s = 2201.16;
  s.distance_m = 1072.4;
  s.max_depth_m = 19.34;
  s.kicks = 1318;
  s.final_position_enu_m = {3.5, -268.9, 0.0};
  s.final_lat_lon = LatLon{52.6266768, 1.2923132};
  s.origin = LatLon{52.62909311, 1.29226164};
  s.final_ellipse = {7.34, 7.30, 169.5};
  s.stride_m = 0.827;
  s.stride_sigma_m = 0.163;
  s.current_en_mps = Eigen::Vector2d(-0.0276, 0.0357);
  s.current_sigma_en_mps = Eigen::Vector2d(0.014, 0.032);
  s.mount_yaw_deg = -24.6;
  s.mount_yaw_sigma_deg = 1.4;
  s.mount_yaw_from_kicks_deg = -24.9;
  s.mount_yaw_from_kicks_sigma_deg = 1.5;
  s.warnings = {"magnetic declination not given"};
  s.not_estimated = {"depth: no pressure"};
  const DiveSummary r = parse_summary_json(summary_json(s), "summary.json");
  EXPECT_EQ(r.source, s.source);
  EXPECT_DOUBLE_EQ(r.duration_s, s.duration_s);
  EXPECT_DOUBLE_EQ(r.distance_m, s.distance_m);
  EXPECT_DOUBLE_EQ(r.max_depth_m, s.max_depth_m);
  EXPECT_EQ(r.kicks, s.kicks);
  EXPECT_DOUBLE_EQ(r.final_position_enu_m.y(), -268.9);
  ASSERT_TRUE(r.final_lat_lon && r.origin && r.stride_m && r.current_en_mps);
  EXPECT_DOUBLE_EQ(r.final_lat_lon->lat_deg, 52.6266768);
  EXPECT_DOUBLE_EQ(r.origin->lon_deg, 1.29226164);
  EXPECT_DOUBLE_EQ(r.final_ellipse.semi_major_m, 7.34);
  EXPECT_DOUBLE_EQ(*r.stride_m, 0.827);
  EXPECT_DOUBLE_EQ(r.current_sigma_en_mps->y(), 0.032);
  ASSERT_TRUE(r.mount_yaw_deg && r.mount_yaw_from_kicks_sigma_deg);
  EXPECT_DOUBLE_EQ(*r.mount_yaw_deg, -24.6);
  EXPECT_DOUBLE_EQ(*r.mount_yaw_sigma_deg, 1.4);
  EXPECT_DOUBLE_EQ(*r.mount_yaw_from_kicks_deg, -24.9);
  EXPECT_DOUBLE_EQ(*r.mount_yaw_from_kicks_sigma_deg, 1.5);
  EXPECT_EQ(r.warnings, s.warnings);
  EXPECT_EQ(r.not_estimated, s.not_estimated);
}

TEST(SummaryReader, OptionalPartsMayBeAbsent) {
  DiveSummary s;
  s.duration_s = 10.0;
  const DiveSummary r = parse_summary_json(summary_json(s), "s.json");
  EXPECT_FALSE(r.origin.has_value());
  EXPECT_FALSE(r.stride_m.has_value());
  EXPECT_FALSE(r.current_en_mps.has_value());
  EXPECT_FALSE(r.mount_yaw_deg.has_value());
}

TEST(SummaryReader, MalformedJsonNamesLineAndColumn) {
  try {
    (void)parse_summary_json("{\n  \"duration_s\": 1,\n  \"distance_m\": oops\n}", "bad.json");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "bad.json");
    EXPECT_EQ(error.line(), 3u);
    EXPECT_GT(error.column(), 10u);
  }
  EXPECT_THROW((void)parse_summary_json("{\"duration_s\": \"long\"}", "x.json"), InputError);
  EXPECT_THROW((void)parse_summary_json("[1, 2]", "x.json"), InputError);
}

// nlohmann throws out_of_range, not parse_error, for a number beyond a double: it must still be
// the file's error at its line and column, not an exception that escapes the reader.
TEST(SummaryReader, NumberBeyondADoubleIsAnInputErrorAtItsPlace) {
  try {
    (void)parse_summary_json("{\n  \"duration_s\": 1e1013\n}", "huge.json");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "huge.json");
    EXPECT_EQ(error.line(), 2u);
  }
}

}  // namespace
}  // namespace divenav
