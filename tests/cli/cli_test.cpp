// The command line as a user meets it: round trips through files and the errors bad files give.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/file_text.hpp"
#include "support/test_paths.hpp"
#include "track/track_io.hpp"

namespace divenav {
namespace {

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(Cli, SimulateThenProcessThenCompareThroughFiles) {
  const auto dir = test::scratch_dir("cli_round_trip");
  std::string output;
  ASSERT_EQ(test::run_divenav(
                "simulate --scenario dive --duration 600 --rate 20 --seed 5 --out " + dir.string(),
                &output),
            0)
      << output;
  const std::string log_before = read_file_text(dir / "log.csv");
  ASSERT_EQ(
      test::run_divenav(
          "process " + (dir / "log.csv").string() + " --out " + dir.string() + " --quiet", &output),
      0)
      << output;
  EXPECT_EQ(read_file_text(dir / "log.csv"), log_before) << "the input log must never be modified";
  const Track track = read_track_csv(dir / "track.csv");
  EXPECT_GT(track.size(), 8000u);  // a dive of about 450-600 s at 20 Hz
  ASSERT_TRUE(track.origin.has_value());
  const std::string summary = read_file_text(dir / "summary.json");
  EXPECT_NE(summary.find("\"max_depth_m\""), std::string::npos);
  ASSERT_EQ(
      test::run_divenav(
          "compare " + (dir / "track.csv").string() + " " + (dir / "truth.csv").string(), &output),
      0)
      << output;
  EXPECT_NE(output.find("rms_horizontal_m"), std::string::npos);
}

// Without --out the outputs go to ./LOGNAME.divenav/ in the current folder: nothing is written
// next to the log (its folder may be read-only shared data).
TEST(Cli, ProcessWithoutOutWritesIntoTheCurrentFolderNotNextToTheLog) {
  const auto dir = test::scratch_dir("cli_default_out");
  const auto input = dir / "input";
  const auto work = dir / "work";
  std::filesystem::create_directories(work);
  std::string output;
  ASSERT_EQ(
      test::run_divenav(
          "simulate --scenario straight --duration 60 --rate 20 --seed 2 --out " + input.string(),
          &output),
      0)
      << output;
  const auto listing = [](const std::filesystem::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<std::string> before = listing(input);
  ASSERT_EQ(test::run_divenav("process " + (input / "log.csv").string(), &output,
                              "cd '" + work.string() + "' &&"),
            0)
      << output;
  EXPECT_EQ(listing(input), before) << "nothing may be written next to the log";
  EXPECT_GT(read_track_csv(work / "log.divenav" / "track.csv").size(), 1000u);
  EXPECT_TRUE(std::filesystem::exists(work / "log.divenav" / "summary.json"));
  EXPECT_NE(output.find("log.divenav/track.csv"), std::string::npos) << output;
}

// --timings lists every step with its wall time and a total that is their sum.
TEST(Cli, ProcessTimingsListEveryStepAndTheirSum) {
  const auto dir = test::scratch_dir("cli_timings");
  std::string output;
  ASSERT_EQ(
      test::run_divenav(
          "simulate --scenario straight --duration 60 --rate 20 --seed 2 --out " + dir.string(),
          &output),
      0)
      << output;
  ASSERT_EQ(test::run_divenav("process " + (dir / "log.csv").string() + " --out " + dir.string() +
                                  " --quiet --timings",
                              &output),
            0)
      << output;
  double sum_s = 0.0;
  double total_s = -1.0;
  std::istringstream lines(output);
  std::vector<std::string> steps;
  for (std::string line; std::getline(lines, line);) {
    const auto number_at = line.find_last_of(' ', line.size() - 3);
    ASSERT_NE(number_at, std::string::npos) << line;
    ASSERT_EQ(line.substr(line.size() - 2), " s") << line;
    const double wall_s = std::stod(line.substr(number_at + 1));
    std::string name = line.substr(0, line.find_last_not_of(' ', number_at) + 1);
    name.erase(0, name.find_first_not_of(' '));
    EXPECT_GE(wall_s, 0.0) << line;
    if (name == "total") {
      total_s = wall_s;
    } else {
      sum_s += wall_s;
      steps.push_back(name);
    }
  }
  const std::vector<std::string> expected = {
      "reading the log",           "calibration", "reading rows", "depth",
      "attitude and motion modes", "position",    "summary",      "writing the outputs"};
  EXPECT_EQ(steps, expected) << output;
  EXPECT_NEAR(total_s, sum_s, 0.001 * static_cast<double>(steps.size())) << output;
}

TEST(Cli, BadLogNamesFileLineAndColumn) {
  const auto dir = test::scratch_dir("cli_bad_log");
  write(dir / "bad.csv", "t,ax,ay,az,gx,gy,gz\n0,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,zero,0\n");
  std::string output;
  EXPECT_EQ(test::run_divenav("process " + (dir / "bad.csv").string() + " --out " + dir.string(),
                              &output),
            1);
  EXPECT_NE(output.find("bad.csv:3:16: column 'gy': 'zero' is not a number"), std::string::npos)
      << output;
  EXPECT_FALSE(std::filesystem::exists(dir / "track.csv")) << "nothing is half-written on error";
}

TEST(Cli, WithoutADisplayTheWindowCommandSaysWhatToDoInsteadOfAborting) {
  std::string output;
  const int code =
      test::run_divenav("", &output, "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM");
  ASSERT_NE(code, -1) << "killed by a signal: " << output;
  if (DIVENAV_HAS_WINDOW) {
    EXPECT_EQ(code, 2) << output;
    EXPECT_NE(output.find("no display"), std::string::npos) << output;
    EXPECT_NE(output.find("divenav --help"), std::string::npos) << output;
  } else {
    EXPECT_EQ(code, 0) << output;  // a build without the window prints its help
    EXPECT_NE(output.find("commands:"), std::string::npos) << output;
  }
}

TEST(Cli, MissingFileAndUnknownOptionAreReported) {
  std::string output;
  EXPECT_EQ(test::run_divenav("process /nonexistent/log.csv", &output), 1);
  EXPECT_NE(output.find("/nonexistent/log.csv"), std::string::npos) << output;
  EXPECT_EQ(test::run_divenav("process x.csv --stirde 0.9", &output), 2);
  EXPECT_NE(output.find("unknown option --stirde"), std::string::npos) << output;
  EXPECT_EQ(test::run_divenav("frobnicate", &output), 2);
}

TEST(Cli, ProcessesRealXioRecording) {
  DIVENAV_REQUIRE_SHARED(path, "xio/fusion_sensor_data.csv.gz");
  const auto dir = test::scratch_dir("cli_xio");
  std::string output;
  ASSERT_EQ(test::run_divenav("process " + path.string() + " --platform foot --out " + dir.string(),
                              &output),
            0)
      << output;
  const Track track = read_track_csv(dir / "track.csv");
  EXPECT_GT(track.size(), 10000u);  // 135 s at 100 Hz
}

}  // namespace
}  // namespace divenav
