// The signal layer on real recordings (../shared/data, skipped when absent): rest detection
// against BROAD's optical "moving" flag, and stride counting on the x-io foot-mounted walks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <tuple>

#include "io/csv_fields.hpp"
#include "io/file_text.hpp"
#include "io/log_reader.hpp"
#include "modes/mode_detector.hpp"
#include "signal/rest_detector.hpp"
#include "support/test_paths.hpp"

namespace divenav {
namespace {

// The `moving` column (6th) of a BROAD truth file, one value per log row.
std::vector<bool> broad_moving(const std::filesystem::path& truth) {
  const std::string text = read_file_text(truth);
  LineCursor cursor(text);
  std::string_view line;
  std::vector<FieldSpan> fields;
  std::vector<bool> moving;
  cursor.next(line);  // header
  while (cursor.next(line)) {
    split_csv_line(line, fields);
    double value = 0.0;
    EXPECT_EQ(parse_number(fields.at(5).text, value), NumberStatus::ok) << line;
    moving.push_back(value > 0.5);
  }
  return moving;
}

struct Agreement {
  double still_found = 0.0;     // fraction of still rows flagged
  double moving_flagged = 0.0;  // fraction of moving rows flagged
};

Agreement agreement(const std::vector<bool>& moving, const std::vector<bool>& flagged) {
  double still = 0, moving_rows = 0, still_hit = 0, moving_hit = 0;
  for (std::size_t i = 0; i < moving.size() && i < flagged.size(); ++i) {
    if (moving[i]) {
      ++moving_rows;
      moving_hit += flagged[i];
    } else {
      ++still;
      still_hit += flagged[i];
    }
  }
  return {still_hit / still, moving_hit / moving_rows};
}

// Every BROAD trial starts and ends with the IMU lying still; the optical system marks the rest
// as moving. The static detector must never call a moving row static and find most still ones;
// the motion mode "rest" must hold all still rows and few moving ones (slow hand motions).
TEST(SignalRealData, BroadRestMatchesTheOpticalMovingFlag) {
  for (const char* trial :
       {"02_undisturbed_slow_rotation_B", "07_undisturbed_fast_rotation_B",
        "10_undisturbed_slow_translation_A", "16_undisturbed_fast_translation_B",
        "24_disturbed_tapping_A", "32_disturbed_attached_magnet_1cm"}) {
    const std::string name = std::string("broad/") + trial;
    const auto log_path = test::shared_data(name + ".csv.gz");
    const auto truth_path = test::shared_data(name + ".truth.csv.gz");
    if (log_path.empty() || truth_path.empty())
      GTEST_SKIP() << name << " not present in ../shared/data";
    const SensorLog log = read_sensor_log(log_path);
    const std::vector<bool> moving = broad_moving(truth_path);
    ASSERT_EQ(moving.size(), log.size()) << trial;
    const RestDetection rest = detect_rest(log);
    std::vector<bool> static_row(log.size(), false);
    for (std::size_t i = 0; i < rest.index.size(); ++i)
      static_row[rest.index.rows[i]] = rest.at_rest[i];
    const Agreement s = agreement(moving, static_row);
    EXPECT_GT(s.still_found, 0.9) << trial;
    EXPECT_LT(s.moving_flagged, 0.002) << trial;
    const ModeDetection modes = detect_motion_modes(log, mode_settings_for(Platform::foot));
    std::vector<bool> rest_mode(log.size());
    for (std::size_t i = 0; i < log.size(); ++i)
      rest_mode[i] = modes.mode_per_row[i] == MotionMode::rest;
    const Agreement m = agreement(moving, rest_mode);
    // The figures of docs/benchmarks-signal.md.
    std::printf(
        "%-36s static: %5.1f%% of still rows, %.2f%% of moving | rest mode: %5.1f%%, %.2f%%\n",
        trial, 100.0 * s.still_found, 100.0 * s.moving_flagged, 100.0 * m.still_found,
        100.0 * m.moving_flagged);
    EXPECT_GT(m.still_found, 0.95) << trial;
    EXPECT_LT(m.moving_flagged, 0.10) << trial;
  }
}

// The x-io foot-mounted walks, counted apart: peaks of the pitch rate above 200 deg/s, at least
// 0.7 s apart, give 15-16 strides (median 1.18 s) on the short walk and 36-37 (median 1.21 s)
// on the long one. Each stride is one "kick" cycle of the foot platform.
TEST(SignalRealData, XioWalkStrides) {
  DIVENAV_REQUIRE_SHARED(short_walk, "xio/gait_short_walk.csv.gz");
  DIVENAV_REQUIRE_SHARED(long_walk, "xio/gait_long_walk.csv.gz");
  for (const auto& [path, strides, period_s] :
       {std::tuple{short_walk, 15.5, 1.18}, std::tuple{long_walk, 36.5, 1.21}}) {
    const ModeDetection modes =
        detect_motion_modes(read_sensor_log(path), mode_settings_for(Platform::foot));
    EXPECT_NEAR(static_cast<double>(modes.kicks.size()), strides, 2.0) << path;
    std::printf("%s: %zu stride cycles\n", path.filename().c_str(), modes.kicks.size());
    std::vector<double> periods;
    for (const KickCycle& k : modes.kicks) periods.push_back(k.period_s);
    std::nth_element(periods.begin(), periods.begin() + periods.size() / 2, periods.end());
    EXPECT_NEAR(periods[periods.size() / 2], period_s, 0.06) << path;
  }
}

}  // namespace
}  // namespace divenav
