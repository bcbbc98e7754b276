// Several sources into one dive: the clock offset of a dive computer found by cross-correlating
// its depth curve with the phone's pressure depth, a given offset winning, and the wrong dive
// refused.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/source_merge.hpp"
#include "io/input_error.hpp"

namespace divenav {
namespace {

constexpr double kDiveStartInLogS = 200.0;  // the phone starts 200 s before the descent
constexpr double kHpaPerMetre = 1025.0 * 9.80665 / 100.0;

// A 20-minute dive with a multi-level profile, so the correlation has one clear peak.
double true_depth(double t_dive_s) {
  if (t_dive_s < 0.0 || t_dive_s > 1200.0) return 0.0;
  const double envelope = std::min({1.0, t_dive_s / 120.0, (1200.0 - t_dive_s) / 180.0});
  return envelope * (14.0 + 4.0 * std::sin(t_dive_s / 97.0) + 2.0 * std::sin(t_dive_s / 23.0));
}

SensorLog phone_log() {
  SensorLog log;
  log.source = "phone.csv";
  for (int i = 0; i < 10 * 1700; ++i) {  // 10 Hz rows, barometer every row
    const double t = i * 0.1;
    log.t_s.push_back(t);
    log.accel_mps2.emplace_back(0.0, 0.0, 9.81);
    log.gyro_radps.emplace_back(0.0, 0.0, 0.0);
    log.pressure_hpa.push_back(1013.25 + kHpaPerMetre * true_depth(t - kDiveStartInLogS));
  }
  return log;
}

// The computer's clock runs `clock_error_s` behind the phone's; it samples every 10 s.
DiveFile computer_file(double clock_error_s, double phone_start_utc_s, bool same_dive = true) {
  DiveRecord dive;
  dive.start_utc_s = phone_start_utc_s + kDiveStartInLogS - clock_error_s;
  for (int k = 0; k <= 120; ++k) {
    const double t = 10.0 * k;
    dive.samples.push_back(
        {t, same_dive ? true_depth(t) : 9.0 + 8.0 * std::sin(t / 40.0), 12.0, std::nan("")});
  }
  dive.fixes.push_back({0.0, 43.0, 5.0, FixKind::entry});
  dive.fixes.push_back({1200.0, 43.001, 5.002, FixKind::exit});
  dive.fixes.push_back({std::nan(""), 43.0, 5.0, FixKind::site});
  DiveFile file;
  file.source = "computer.fit";
  file.format = "fit";
  file.dives.push_back(dive);
  return file;
}

TEST(SourceMerge, ClockOffsetFromTheDepthCurves) {
  const double phone_start = 1.7e9;
  const MergedLog merged =
      merge_sources(phone_log(), phone_start, {{computer_file(37.4, phone_start), 1}});
  ASSERT_EQ(merged.sources.size(), 2u);
  EXPECT_NEAR(merged.sources[1].clock_offset_s, 37.4, 0.5);
  EXPECT_GT(*merged.sources[1].correlation, 0.99);
  // The computer's depth now on the phone's rows, at the right time.
  const std::size_t row = static_cast<std::size_t>((kDiveStartInLogS + 600.0) * 10.0);
  EXPECT_NEAR(merged.log.depth_m[row], true_depth(600.0), 0.3);
  EXPECT_NEAR(merged.log.temp_c[row], 12.0, 1e-9);
  // Entry and exit fixes moved onto the phone's clock; the untimed site is not a fix.
  ASSERT_EQ(merged.log.fixes.size(), 2u);
  EXPECT_NEAR(merged.log.fixes[0].t_s, kDiveStartInLogS, 0.5);
  EXPECT_NEAR(merged.log.fixes[1].t_s, kDiveStartInLogS + 1200.0, 0.5);
}

TEST(SourceMerge, UnknownClocksAreSearchedOverTheWholeRecording) {
  const MergedLog merged = merge_sources(phone_log(), std::nullopt, {{computer_file(0.0, 0.0), 1}});
  // Without clocks the nominal alignment is "both start together": the lag is the 200 s.
  EXPECT_NEAR(merged.sources[1].clock_offset_s, kDiveStartInLogS, 0.5);
}

TEST(SourceMerge, AGivenOffsetWins) {
  MergeSettings settings;
  settings.given_offsets_s["computer.fit"] = 10.0;
  const MergedLog merged =
      merge_sources(phone_log(), 1.7e9, {{computer_file(37.4, 1.7e9), 1}}, settings);
  EXPECT_DOUBLE_EQ(merged.sources[1].clock_offset_s, 10.0);
  EXPECT_TRUE(merged.sources[1].given);
  EXPECT_FALSE(merged.sources[1].correlation.has_value());
}

TEST(SourceMerge, TheWrongDiveIsRefused) {
  try {
    (void)merge_sources(phone_log(), 1.7e9, {{computer_file(0.0, 1.7e9, false), 1}});
    FAIL() << "a different dive was merged";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("computer.fit: its depth curve does not match"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace divenav
