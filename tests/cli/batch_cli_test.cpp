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
  static void SetUpTestSuite() {
    scratch_ = new fs::path(test::scratch_dir("batch_cli"));
    tree_ = new fs::path(*scratch_ / "tree");
    truth_a_ = new Track(simulated_log(*scratch_, *tree_ / "site_a" / "dive1" / "log.csv", 1, 20));
    truth_b_ = new Track(simulated_log(*scratch_, *tree_ / "site_b" / "log.csv", 2, 10));
    write(*tree_ / "site_b" / "broken.csv",
          "t,ax,ay,az,gx,gy,gz\n0,0,0,9.8,0,0,0\n0.05,0,zero,9.8,0,0,0\n");
    write(*tree_ / "notes.txt", "dive plan for Saturday: meet at the pier at nine\n");
    write(*tree_ / "computer" / "log.ssrf",
          "<divelog program='subsurface' version='3'><dives>\n"
          "<dive number='1' date='2024-05-01' time='09:00:00'><divecomputer model='Perdix'>\n"
          "<sample time='0:00 min' depth='0.0 m'/><sample time='5:00 min' depth='12.5 m'/>\n"
          "<sample time='10:00 min' depth='0.0 m'/></divecomputer></dive>\n"
          "<dive number='2' date='2024-05-01' time='13:00:00'><divecomputer model='Perdix'>\n"
          "<sample time='0:00 min' depth='0.0 m'/><sample time='20:00 min' depth='7.0 m'/>\n"
          "</divecomputer></dive></dives></divelog>\n");
  }
  static void TearDownTestSuite() {
    delete truth_b_;
    delete truth_a_;
    delete tree_;
    delete scratch_;
  }
  static fs::path* scratch_;
  static fs::path* tree_;
  static Track* truth_a_;
  static Track* truth_b_;
};
fs::path* BatchCli::scratch_ = nullptr;
fs::path* BatchCli::tree_ = nullptr;
Track* BatchCli::truth_a_ = nullptr;
Track* BatchCli::truth_b_ = nullptr;

TEST_F(BatchCli, ProcessesEveryDiveSkipsTheRestAndListsTheFailure) {
  const auto before = snapshot(*tree_);
  const fs::path out = *scratch_ / "out";
  std::string output;
  EXPECT_EQ(test::run_divenav("batch " + tree_->string() + " --out " + out.string() + " --jobs 2",
                              &output),
            1)
      << output;
  EXPECT_NE(output.find("these inputs failed:\n  site_b/broken.csv: "), std::string::npos)
      << output;
  EXPECT_NE(output.find("batch: 5/5 inputs, 1 failed, 1 skipped"), std::string::npos) << output;
  EXPECT_EQ(snapshot(*tree_), before) << "the batch wrote into or changed its input tree";

  const auto rows = summary_rows(out / "summary.csv");
  ASSERT_EQ(rows.size(), 6u);  // 2 logs, 2 dives of the computer, the broken log, the note
  // The reconstructions against the simulator's truth: duration to a sample, depth from the
  // pressure sensor to 0.5 m, the path to 15 %.
  for (const auto& [file, truth] :
       {std::pair{"site_a/dive1/log.csv#1", truth_a_}, std::pair{"site_b/log.csv#1", truth_b_}}) {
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

  const auto& broken = rows.at("site_b/broken.csv#");
  EXPECT_EQ(broken.at("status"), "failed");
  EXPECT_NE(broken.at("message").find("broken.csv:3:"), std::string::npos)
      << broken.at("message");  // file:line:column
  EXPECT_EQ(rows.at("notes.txt#").at("status"), "skipped");
}

TEST_F(BatchCli, TheSameTreeGivesTheSameSummaryWithOneJobOrTwo) {
  const fs::path one = *scratch_ / "one";
  const fs::path two = *scratch_ / "two";
  std::string output;
  EXPECT_EQ(test::run_divenav("batch " + tree_->string() + " --out " + one.string() + " --jobs 1",
                              &output),
            1)
      << output;
  EXPECT_EQ(test::run_divenav("batch " + tree_->string() + " --out " + two.string() + " --jobs 2",
                              &output),
            1)
      << output;
  EXPECT_EQ(read_file_text(one / "summary.csv"), read_file_text(two / "summary.csv"));
}

TEST_F(BatchCli, RefusesAnOutputFolderInsideTheInputs) {
  std::string output;
  EXPECT_EQ(
      test::run_divenav(
          "batch " + tree_->string() + " --out " + (*tree_ / "site_a" / "out").string(), &output),
      2)
      << output;
  EXPECT_NE(output.find("lies inside DIR"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(*tree_ / "site_a" / "out"));
}

}  // namespace
}  // namespace divenav
