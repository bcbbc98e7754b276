// divenav batch end to end on a small tree: two simulated logs, a dive computer's file of two
// dives, a malformed log and a file that is no dive. Checks summary.csv against the simulator's
// settings, the output folders, the exit code and list of failures, and that the input tree is
// left exactly as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include "io/file_text.hpp"
#include "sim/truth_io.hpp"
#include "support/test_paths.hpp"

namespace divenav {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// A simulated dive's log.csv copied into the tree (only the log: truth.csv would be one more
// CSV there); its truth stays in the scratch folder.
Track simulated_log(const fs::path& scratch, const fs::path& to, int seed, int rate_hz) {
  const fs::path simulated = scratch / ("sim" + std::to_string(seed));
  std::string output;
  EXPECT_EQ(test::run_divenav("simulate --scenario dive --duration 420 --rate " +
                                  std::to_string(rate_hz) + " --seed " + std::to_string(seed) +
                                  " --out " + simulated.string(),
                              &output),
            0)
      << output;
  fs::create_directories(to.parent_path());
  fs::copy_file(simulated / "log.csv", to);
  return read_truth_csv(simulated / "truth.csv").track;
}

double max_depth_m(const Track& track) {
  return *std::max_element(track.depth_m.begin(), track.depth_m.end());
}

double horizontal_path_m(const Track& track) {
  double path_m = 0.0;
  for (std::size_t i = 1; i < track.size(); ++i) {
    path_m += (track.position_enu_m[i] - track.position_enu_m[i - 1]).head<2>().norm();
  }
  return path_m;
}

// Every file of the tree with its content, to show the batch changed nothing there.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    files[entry.path().lexically_relative(root).generic_string()] =
        entry.is_regular_file() ? read_file_text(entry.path()) : "(folder)";
  }
  return files;
}

// summary.csv's rows by "file#dive", each as column name -> text.
std::map<std::string, std::map<std::string, std::string>> summary_rows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "file,format,dive,duration_s,max_depth_m,distance_m,end_error_m,status,message");
  const std::vector<std::string> names = {"file",        "format",      "dive",
                                          "duration_s",  "max_depth_m", "distance_m",
                                          "end_error_m", "status",      "message"};
  std::map<std::string, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::size_t at = 0;
    for (std::size_t k = 0; k < names.size(); ++k) {
      std::string cell;
      if (at < line.size() && line[at] == '"') {  // quoted: up to the closing quote
        for (++at; at < line.size(); ++at) {
          if (line[at] == '"' && (at + 1 >= line.size() || line[at + 1] != '"')) break;
          if (line[at] == '"') ++at;
          cell += line[at];
        }
        at += 2;
      } else {
        const std::size_t comma = std::min(line.find(',', at), line.size());
        cell = line.substr(at, comma - at);
        at = comma + 1;
      }
      row[names[k]] = cell;
    }
    rows[row["file"] + "#" + row["dive"]] = row;
  }
  return rows;
}

class BatchCli : public ::testing::Test {
 protected:
  // Each test its own tree: CTest runs them as parallel processes.
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    scratch_ = test::scratch_dir("batch_cli_" + name);
    tree_ = scratch_ / "tree";
    truth_a_ = simulated_log(scratch_, tree_ / "site_a" / "dive1" / "log.csv", 1, 20);
    truth_b_ = simulated_log(scratch_, tree_ / "site_b" / "log.csv", 2, 10);
    write(tree_ / "site_b" / "broken.csv",
          "t,ax,ay,az,gx,gy,gz\n0,0,0,9.8,0,0,0\n0.05,0,zero,9.8,0,0,0\n");
    // A scooter console's route: 20 m north at 5 m, surfacing, 2 m more (formats test's file).
    std::string scooter =
        "Date,Time,Pos3Dx,Pos3Dy,Pos3Dz,Course,Pitch,Roll,Distance,Speed,Temp,BattV\n";
    for (int i = 0; i <= 10; ++i) {
      scooter += "1.6.2025,10:00:" + std::string(i < 5 ? "0" : "") + std::to_string(2 * i) + "," +
                 std::to_string(2 * i) + ",0," + (i < 10 ? "5" : "0.2") + ",0,0,0," +
                 std::to_string(2 * i) + ",60,20,4.1\n";
    }
    scooter += "1.6.2025,10:00:22,22,0,0.1,0,0,0,22,60,20,4.1\n";
    write(tree_ / "scooter" / "console.csv", scooter);
    write(tree_ / "notes.txt", "dive plan for Saturday: meet at the pier at nine\n");
    write(tree_ / "computer" / "log.ssrf",
          "<divelog program='subsurface' version='3'><dives>\n"
          "<dive number='1' date='2024-05-01' time='09:00:00'><divecomputer model='Perdix'>\n"
          "<sample time='0:00 min' depth='0.0 m'/><sample time='5:00 min' depth='12.5 m'/>\n"
          "<sample time='10:00 min' depth='0.0 m'/></divecomputer></dive>\n"
          "<dive number='2' date='2024-05-01' time='13:00:00'><divecomputer model='Perdix'>\n"
          "<sample time='0:00 min' depth='0.0 m'/><sample time='20:00 min' depth='7.0 m'/>\n"
          "</divecomputer></dive></dives></divelog>\n");
  }
  fs::path scratch_;
  fs::path tree_;
  Track truth_a_;
  Track truth_b_;
};

TEST_F(BatchCli, ProcessesEveryDiveSkipsTheRestAndListsTheFailure) {
  const auto before = snapshot(tree_);
  const fs::path out = scratch_ / "out";
  std::string output;
  EXPECT_EQ(test::run_divenav("batch " + tree_.string() + " --out " + out.string() + " --jobs 2",
                              &output),
            1)
      << output;
  EXPECT_NE(output.find("these inputs failed:\n  site_b/broken.csv: "), std::string::npos)
      << output;
  EXPECT_NE(output.find("batch: 6/6 inputs, 1 failed, 1 skipped"), std::string::npos) << output;
  EXPECT_EQ(snapshot(tree_), before) << "the batch wrote into or changed its input tree";

  const auto rows = summary_rows(out / "summary.csv");
  // 2 logs, 2 dives of the computer, the scooter, the broken log, the note
  ASSERT_EQ(rows.size(), 7u);
  // The reconstructions against the simulator's truth: duration to a sample, depth from the
  // pressure sensor to 0.5 m, the path to 15 %.
  for (const auto& [file, truth] :
       {std::pair{"site_a/dive1/log.csv#1", &truth_a_}, std::pair{"site_b/log.csv#1", &truth_b_}}) {
    SCOPED_TRACE(file);
    const auto& row = rows.at(file);
    EXPECT_EQ(row.at("status"), "ok");
    EXPECT_EQ(row.at("format"), "divenav-csv");
    EXPECT_NEAR(std::stod(row.at("duration_s")), truth->t_s.back() - truth->t_s.front(), 0.15);
    EXPECT_NEAR(std::stod(row.at("max_depth_m")), max_depth_m(*truth), 0.5);
    EXPECT_NEAR(std::stod(row.at("distance_m")), horizontal_path_m(*truth),
                0.15 * horizontal_path_m(*truth));
    EXPECT_FALSE(row.at("end_error_m").empty());  // the log has an exit fix
  }
  EXPECT_TRUE(fs::exists(out / "site_a" / "dive1" / "log.csv" / "track.csv"));
  EXPECT_TRUE(fs::exists(out / "site_b" / "log.csv" / "summary.json"));

  const auto& second_dive = rows.at("computer/log.ssrf#2");
  EXPECT_EQ(second_dive.at("format"), "subsurface-xml");
  EXPECT_DOUBLE_EQ(std::stod(second_dive.at("duration_s")), 1200.0);
  EXPECT_DOUBLE_EQ(std::stod(second_dive.at("max_depth_m")), 7.0);
  EXPECT_EQ(second_dive.at("distance_m"), "");  // no route: nothing invented
  EXPECT_DOUBLE_EQ(std::stod(rows.at("computer/log.ssrf#1").at("max_depth_m")), 12.5);
  EXPECT_TRUE(fs::exists(out / "computer" / "log.ssrf" / "inspection.json"));

  const auto& scooter = rows.at("scooter/console.csv#1");
  EXPECT_EQ(scooter.at("format"), "seacraft-csv");
  EXPECT_NEAR(std::stod(scooter.at("distance_m")), 22.0, 1e-6);  // the route's own path
  EXPECT_DOUBLE_EQ(std::stod(scooter.at("duration_s")), 22.0);
  EXPECT_EQ(scooter.at("end_error_m"), "");  // no geographic fix to compare with
  EXPECT_TRUE(fs::exists(out / "scooter" / "console.csv" / "route-1.csv"));

  const auto& broken = rows.at("site_b/broken.csv#");
  EXPECT_EQ(broken.at("status"), "failed");
  EXPECT_NE(broken.at("message").find("broken.csv:3:"), std::string::npos)
      << broken.at("message");  // file:line:column
  EXPECT_EQ(rows.at("notes.txt#").at("status"), "skipped");
}

TEST_F(BatchCli, TheSameTreeGivesTheSameSummaryWithOneJobOrTwo) {
  const fs::path one = scratch_ / "one";
  const fs::path two = scratch_ / "two";
  std::string output;
  EXPECT_EQ(test::run_divenav("batch " + tree_.string() + " --out " + one.string() + " --jobs 1",
                              &output),
            1)
      << output;
  EXPECT_EQ(test::run_divenav("batch " + tree_.string() + " --out " + two.string() + " --jobs 2",
                              &output),
            1)
      << output;
  EXPECT_EQ(read_file_text(one / "summary.csv"), read_file_text(two / "summary.csv"));
}

TEST_F(BatchCli, RefusesAnOutputFolderInsideTheInputs) {
  std::string output;
  EXPECT_EQ(
      test::run_divenav("batch " + tree_.string() + " --out " + (tree_ / "site_a" / "out").string(),
                        &output),
      2)
      << output;
  EXPECT_NE(output.find("lies inside DIR"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(tree_ / "site_a" / "out"));
}

// A phone recording is a folder of CSV files: one input (its format from the member names),
// never each CSV alone; phyphox's own meta/ subfolder belongs to its recording. A folder holding
// two recordings is no recording itself.
TEST(BatchCliFolders, EachRecordingFolderIsOneInput) {
  const fs::path scratch = test::scratch_dir("batch_cli_folders");
  const fs::path tree = scratch / "tree";
  const std::string xyz = "time,seconds_elapsed,z,y,x\n1717236000000000000,0,0.1,0,0.2\n";
  for (const char* name : {"Accelerometer.csv", "Gravity.csv", "Gyroscope.csv"}) {
    write(tree / "phone" / "logger" / name, xyz);
  }
  write(tree / "phone" / "logger" / "Metadata.csv",
        "version,device name,recording time,platform\n3,phone,2024-06-01_10-00-00,iOS\n");
  write(tree / "phone" / "phyphox" / "Raw Data.csv",
        "\"Time (s)\",\"Acceleration x (m/s^2)\"\n0,0.1\n");
  write(tree / "phone" / "phyphox" / "meta" / "time.csv", "\"event\",\"experiment time\"\n");
  write(tree / "phone" / "phyphox" / "meta" / "device.csv", "\"property\",\"value\"\n");
  std::string output;
  (void)test::run_divenav("batch " + tree.string() + " --out " + (scratch / "out").string(),
                          &output);
  const auto rows = summary_rows(scratch / "out" / "summary.csv");
  ASSERT_EQ(rows.size(), 2u) << output;
  EXPECT_EQ(rows.begin()->first.substr(0, rows.begin()->first.find('#')), "phone/logger");
  EXPECT_EQ(rows.begin()->second.at("format"), "sensor-logger");
  EXPECT_EQ(std::next(rows.begin())->first.substr(0, 13), "phone/phyphox");
  EXPECT_EQ(std::next(rows.begin())->second.at("format"), "phyphox");
}

}  // namespace
}  // namespace divenav
