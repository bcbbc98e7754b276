// The command line as a user meets it: round trips through files and the errors bad files give.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/file_text.hpp"
#include "modes/motion_mode.hpp"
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

// `process --modes learned` labels the track with the shipped forest and says so in the summary;
// a forest file that is not one is an error naming it, and nothing half-done is claimed.
// The `mode` column of a simulation's truth.csv.
std::vector<MotionMode> truth_modes(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<MotionMode> modes;
  std::size_t column = std::string::npos;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    for (std::size_t start = 0;;) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(line.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (column == std::string::npos) {
      column = static_cast<std::size_t>(std::find(fields.begin(), fields.end(), "mode") -
                                        fields.begin());
      continue;
    }
    modes.push_back(motion_mode_from_string(fields.at(column)).value_or(MotionMode::unknown));
  }
  return modes;
}

TEST(Cli, ProcessWithTheLearnedModes) {
  const auto dir = test::scratch_dir("cli_learned_modes");
  std::string output;
  ASSERT_EQ(
      test::run_divenav(
          "simulate --scenario dive --duration 600 --seed 9 --grade phone --out " + dir.string(),
          &output),
      0)
      << output;
  const std::string log = (dir / "log.csv").string();
  ASSERT_EQ(test::run_divenav(
                "process " + log + " --modes learned --quiet --out " + (dir / "learned").string(),
                &output),
            0)
      << output;
  EXPECT_NE(
      read_file_text(dir / "learned" / "summary.json").find("\"modes_classifier\": \"learned: "),
      std::string::npos);
  const Track learned = read_track_csv(dir / "learned" / "track.csv");
  const std::vector<MotionMode> truth = truth_modes(dir / "truth.csv");
  ASSERT_EQ(learned.mode.size(), truth.size());
  std::size_t same = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) same += learned.mode[i] == truth[i];
  EXPECT_GT(static_cast<double>(same) / static_cast<double>(truth.size()), 0.95);

  write(dir / "not_a_forest.yml", "%YAML:1.0\n---\ndivenav_feature_count: 2\n");
  EXPECT_NE(test::run_divenav("process " + log + " --modes learned --modes-model " +
                                  (dir / "not_a_forest.yml").string() + " --out " +
                                  (dir / "bad").string(),
                              &output),
            0);
  EXPECT_NE(output.find("not_a_forest.yml"), std::string::npos) << output;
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
