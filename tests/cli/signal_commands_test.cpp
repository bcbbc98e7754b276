// End-to-end runs of the signal-layer commands: analyze, noise, calibrate.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "calib/device_profile.hpp"
#include "io/csv_fields.hpp"
#include "support/test_paths.hpp"

namespace divenav {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(SignalCommands, AnalyzeWritesTheSeedSignals) {
  const auto dir = test::scratch_dir("cli_analyze");
  std::string output;
  ASSERT_EQ(test::run_divenav("simulate --scenario straight --seed 4 --grade mems-good --out '" +
                                  dir.string() + "'",
                              &output),
            0)
      << output;
  ASSERT_EQ(
      test::run_divenav("analyze '" + (dir / "log.csv").string() + "' --platform vehicle --out '" +
                            (dir / "analysis").string() + "'",
                        &output),
      0)
      << output;
  EXPECT_NE(output.find("zero-phase"), std::string::npos) << output;
  const std::string signals = read_text(dir / "analysis" / "signals.csv");
  EXPECT_EQ(signals.substr(0, signals.find('\n')),
            "t_s,ax_band_mps2,ay_band_mps2,az_band_mps2,magnitude_mps2,magnitude_band_mps2,"
            "magnitude_smooth_mps2,heading_deg,mode,settled,forward_accel_mps2");
  // 100 Hz log brought to 20 Hz frames: about a fifth of the rows.
  const std::size_t log_rows = line_count(read_text(dir / "log.csv"));
  EXPECT_NEAR(static_cast<double>(line_count(signals)), log_rows / 5.0, 5.0);
  // The first frames depend on the filters' padding: flagged and their band cells left empty.
  const std::string first = signals.substr(signals.find('\n') + 1, 40);
  EXPECT_EQ(first.find(",,,,"), first.find(',')) << first;
  const std::string kicks = read_text(dir / "analysis" / "kicks.csv");
  EXPECT_EQ(line_count(kicks), 1u + 9u);  // header and the ride's 9 pushes
  EXPECT_NE(read_text(dir / "analysis" / "analysis.json").find("\"settle_time_s\""),
            std::string::npos);
}

TEST(SignalCommands, NoiseOnAStaticLogAndItsErrors) {
  const auto dir = test::scratch_dir("cli_noise");
  std::string output;
  ASSERT_EQ(test::run_divenav("simulate --scenario static --seed 2 --duration 120 --grade phone "
                              "--no-mag --out '" +
                                  dir.string() + "'",
                              &output),
            0)
      << output;
  ASSERT_EQ(test::run_divenav("noise '" + (dir / "log.csv").string() + "' --out '" +
                                  (dir / "noise").string() + "'",
                              &output),
            0)
      << output;
  EXPECT_NE(output.find("gyro   x"), std::string::npos) << output;
  const std::string allan = read_text(dir / "noise" / "allan.csv");
  EXPECT_EQ(allan.substr(0, allan.find('\n')),
            "sensor,axis,tau_s,adev,relative_error,white_line,bias_line,rate_walk_line");
  EXPECT_GT(line_count(allan), 6u * 20u);
  EXPECT_EQ(test::run_divenav("noise /nonexistent/log.csv", &output), 1);
  EXPECT_NE(output.find("/nonexistent/log.csv"), std::string::npos) << output;
  EXPECT_EQ(test::run_divenav("noise", &output), 2);  // usage
  EXPECT_NE(output.find("usage:"), std::string::npos) << output;
}

TEST(SignalCommands, CalibrateSavesAProfileThatAnalyzeReuses) {
  const auto dir = test::scratch_dir("cli_calibrate");
  std::string output;
  ASSERT_EQ(test::run_divenav("simulate --scenario dive --duration 420 --seed 3 --grade mems-good "
                              "--out '" +
                                  dir.string() + "'",
                              &output),
            0)
      << output;
  const std::string profile = (dir / "profile.json").string();
  ASSERT_EQ(test::run_divenav("calibrate '" + (dir / "log.csv").string() +
                                  "' --field-uT 49.4 --out '" + profile + "'",
                              &output),
            0)
      << output;
  EXPECT_NE(output.find("soft iron estimated"), std::string::npos) << output;
  const DeviceCalibration loaded = load_device_profile(profile);
  EXPECT_TRUE(loaded.estimated.mag_soft_iron);
  EXPECT_TRUE(loaded.estimated.gyro_bias);
  ASSERT_EQ(test::run_divenav("analyze '" + (dir / "log.csv").string() + "' --profile '" + profile +
                                  "' --out '" + (dir / "analysis").string() + "'",
                              &output),
            0)
      << output;
  EXPECT_NE(read_text(dir / "analysis" / "analysis.json").find("applied device profile"),
            std::string::npos);
  std::ofstream(dir / "broken.json") << "{ \"divenav_device_profile\": 1,\n  \"device\": }";
  EXPECT_EQ(test::run_divenav("analyze '" + (dir / "log.csv").string() + "' --profile '" +
                                  (dir / "broken.json").string() + "' --out '" + dir.string() + "'",
                              &output),
            1);
  EXPECT_NE(output.find("broken.json:2:"), std::string::npos) << output;
}

}  // namespace
}  // namespace divenav
