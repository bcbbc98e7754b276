// track.csv written in pieces, two formatted at once: the file must hold exactly the bytes of the
// whole-string formatter, in order, for any number of rows around the piece boundaries.
#include <gtest/gtest.h>

#include <cmath>

#include "io/file_text.hpp"
#include "support/test_paths.hpp"
#include "track/track_io.hpp"

namespace divenav {
namespace {

Track numbered_track(std::size_t rows) {
  Track track;
  track.resize(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = 0.01 * static_cast<double>(i);
    track.t_s[i] = t;
    track.position_enu_m[i] = {std::sin(t) * 100.0, std::cos(t) * 50.0, -0.01 * t};
    track.depth_m[i] = 0.01 * t;
    track.device_to_enu[i] = Eigen::Quaterniond(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()));
    track.heading_deg[i] = std::fmod(t * 57.3, 360.0);
    track.heading_sigma_deg[i] = 1.0 + 0.001 * t;
    track.mode[i] = i % 3 == 0 ? MotionMode::kick : MotionMode::glide;
    track.cov_en_m2[i] << 1.0 + t, 0.1 * t, 0.1 * t, 2.0 + t;
    track.speed_mps[i] = 0.5;
    track.temp_c[i] = i % 2 == 0 ? 20.0 : NAN;
  }
  track.origin = LatLon{52.6291, 1.2923};
  return track;
}

TEST(TrackCsvWriter, WritesTheSameBytesAsTheWholeStringFormatter) {
  const auto dir = test::scratch_dir("track_csv_writer");
  // 0 rows; within one piece; exactly one, two and three pieces of 8192 rows; and ragged ends.
  for (const std::size_t rows : {0u, 5u, 8192u, 8193u, 16384u, 16385u, 24577u, 40000u}) {
    const Track track = numbered_track(rows);
    const auto path = dir / ("track_" + std::to_string(rows) + ".csv");
    write_track_csv(path, track);
    EXPECT_EQ(read_file_text(path), format_track_csv(track)) << rows << " rows";
  }
}

}  // namespace
}  // namespace divenav
