// Several sources into one dive: the clock offset of a dive computer found by cross-correlating
// its depth curve with the phone's pressure depth, a given offset winning, and the wrong dive
// refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

// 10 Hz rows, barometer every row, its depth scattered by `noise_m` (1σ, white).
SensorLog phone_log(double noise_m = 0.0) {
  SensorLog log;
  log.source = "phone.csv";
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, noise_m);
  for (int i = 0; i < 10 * 1700; ++i) {
    const double t = i * 0.1;
    log.t_s.push_back(t);
    log.accel_mps2.emplace_back(0.0, 0.0, 9.81);
    log.gyro_radps.emplace_back(0.0, 0.0, 0.0);
    const double depth_m = true_depth(t - kDiveStartInLogS) + (noise_m > 0.0 ? noise(rng) : 0.0);
    log.pressure_hpa.push_back(1013.25 + kHpaPerMetre * depth_m);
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
  // A poor barometer (1 m scatter per 10 Hz sample): the computer's depth is the better one.
  const MergedLog merged =
      merge_sources(phone_log(1.0), phone_start, {{computer_file(37.4, phone_start), 1}});
  EXPECT_EQ(merged.depth_source, "computer.fit");
  EXPECT_EQ(merged.log.meta("depth_source").value_or(""), "computer.fit");
  ASSERT_EQ(merged.sources.size(), 2u);
  EXPECT_NEAR(merged.sources[1].clock_offset_s, 37.4, 0.5);
  EXPECT_GT(*merged.sources[1].correlation, 0.95);  // the barometer's scatter lowers it
  // The computer's depth now on the phone's rows, at the right time.
  const std::size_t row = static_cast<std::size_t>((kDiveStartInLogS + 600.0) * 10.0);
  EXPECT_NEAR(merged.log.depth_m[row], true_depth(600.0), 0.3);
  EXPECT_NEAR(merged.log.temp_c[row], 12.0, 1e-9);
  // Entry and exit fixes moved onto the phone's clock; the untimed site is not a fix.
  ASSERT_EQ(merged.log.fixes.size(), 2u);
  EXPECT_NEAR(merged.log.fixes[0].t_s, kDiveStartInLogS, 0.5);
  EXPECT_NEAR(merged.log.fixes[1].t_s, kDiveStartInLogS + 1200.0, 0.5);
}

// The depth comes from the source that resolves it best at 1 Hz, whichever it is.
TEST(SourceMerge, DepthFromTheBetterSource) {
  const MergedLog clean = merge_sources(phone_log(), 1.7e9, {{computer_file(37.4, 1.7e9), 1}});
  EXPECT_EQ(clean.depth_source, "phone.csv");  // 10 Hz of exact pressure beats 10 s samples
  EXPECT_TRUE(clean.log.depth_m.empty());      // the phone's own pressure depth stays
  EXPECT_LT(clean.sources[0].depth_sigma_m, clean.sources[1].depth_sigma_m);
  ASSERT_EQ(clean.log.fixes.size(), 2u);  // the computer's fixes are taken all the same
  const MergedLog noisy = merge_sources(phone_log(1.0), 1.7e9, {{computer_file(37.4, 1.7e9), 1}});
  EXPECT_GT(noisy.sources[0].depth_sigma_m, noisy.sources[1].depth_sigma_m);
}

// White noise σ alone (fine quantisation, 100 Hz): σ/√100 at 1 Hz; a 0.1 m quantised 1 Hz
// computer at rest: 0.1/√12.
TEST(SourceMerge, DepthSigmaOfKnownSeries) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.2);
  std::vector<double> t, z;
  for (int i = 0; i < 20000; ++i) {
    t.push_back(0.01 * i);
    z.push_back(10.0 + noise(rng));
  }
  EXPECT_NEAR(depth_sigma_1hz_m(t, z), 0.02, 0.002);
  std::vector<double> t1, z1;
  for (int i = 0; i < 600; ++i) {
    t1.push_back(i);
    z1.push_back(i % 2 == 0 ? 10.0 : 10.1);  // quantised, toggling by one step
  }
  EXPECT_GT(depth_sigma_1hz_m(t1, z1), 0.1 / std::sqrt(12.0) - 1e-9);
  EXPECT_EQ(depth_sigma_1hz_m({0.0, 1.0}, {1.0, 2.0}), std::numeric_limits<double>::infinity());
}

// A computer that logs its own route: the route comes along, on the phone's clock, placed at
// the computer's entry fix.
TEST(SourceMerge, TheComputersOwnRouteComesOnThePhonesClock) {
  DiveFile computer = computer_file(37.4, 1.7e9);
  for (int k = 0; k <= 1200; ++k)
    computer.dives[0].route.push_back({1.0 * k, 0.2 * k, 0.0, 5.0, 0.0, 0.2});
  const MergedLog merged = merge_sources(phone_log(), 1.7e9, {{computer, 1}});
  ASSERT_EQ(merged.device_routes.size(), 1u);
  const Track& route = merged.device_routes[0].track;
  EXPECT_EQ(merged.device_routes[0].source, "computer.fit");
  EXPECT_NEAR(route.t_s.front(), kDiveStartInLogS, 0.5);
  ASSERT_TRUE(route.origin.has_value());
  EXPECT_NEAR(route.origin->lat_deg, 43.0, 1e-4);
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
