// `divenav drift` and `divenav process --platform foot` end to end: exit codes, printed figures,
// CSV files.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/test_paths.hpp"

namespace divenav {
namespace {

std::string first_line(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

std::size_t line_count(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(PositionCli, DriftPrintsTablesAndWritesCurves) {
  const auto dir = test::scratch_dir("drift_cli");
  std::string output;
  ASSERT_EQ(
      test::run_divenav("drift --duration 1800 --runs 40 --circle-runs 10 --rate-hz 1 --out '" +
                            dir.string() + "'",
                        &output),
      0)
      << output;
  // The seed's 30-minute figure: ε t^{3/2}/√3 = 44.091 m for ε = 1e-3.
  EXPECT_NE(output.find("44.091"), std::string::npos) << output;
  EXPECT_NE(output.find("fitted order"), std::string::npos);
  EXPECT_EQ(first_line(dir / "accel_drift.csv").rfind("t_s,sigma_1d_theory_m", 0), 0u);
  EXPECT_EQ(line_count(dir / "accel_drift.csv"), 121u);
  EXPECT_EQ(first_line(dir / "heading_drift.csv").rfind("t_s,heading_sigma_theory_deg", 0), 0u);
  EXPECT_EQ(first_line(dir / "scheme_convergence.csv"),
            "order,step_s,position_error_m,velocity_error_mps");
  EXPECT_EQ(line_count(dir / "scheme_convergence.csv"), 11u);
  EXPECT_GT(line_count(dir / "scheme_tracks.csv"), 200u);
  EXPECT_EQ(line_count(dir / "circle_noise.csv"), 4u * 60u + 1u);
}

TEST(PositionCli, DriftRejectsBadOptions) {
  std::string output;
  EXPECT_EQ(test::run_divenav("drift --runs 1", &output), 2) << output;
  EXPECT_EQ(test::run_divenav("drift --epsilon abc", &output), 2) << output;
  EXPECT_NE(output.find("--epsilon"), std::string::npos) << output;
  EXPECT_EQ(test::run_divenav("drift --no-such-option 3", &output), 2) << output;
}

TEST(PositionCli, FootNamesAMissingFile) {
  std::string output;
  EXPECT_EQ(test::run_divenav("process /no/such/walk.csv --platform foot", &output), 1) << output;
  EXPECT_NE(output.find("/no/such/walk.csv"), std::string::npos) << output;
  // The former `divenav foot` is gone: `process --platform foot` prints its figures.
  EXPECT_EQ(test::run_divenav("foot", &output), 2) << output;
}

TEST(PositionCli, FootTracksTheRealShortWalk) {
  DIVENAV_REQUIRE_SHARED(path, "xio/gait_short_walk.csv.gz");
  const auto dir = test::scratch_dir("foot_cli");
  std::string output;
  ASSERT_EQ(
      test::run_divenav(
          "process '" + path.string() + "' --platform foot --out '" + dir.string() + "'", &output),
      0)
      << output;
  EXPECT_NE(output.find("final displacement"), std::string::npos) << output;
  EXPECT_NE(output.find("stance phases"), std::string::npos) << output;
  EXPECT_GT(line_count(dir / "track.csv"), 16000u);
}

// `divenav evaluate --stride-sigma --current-walk` (scripts/ellipse_fit.sh): the noise model
// under test reaches the dead reckoning — without the current's walk the same dive's
// ellipses are narrower, so its median d² rises — and a negative value is refused.
TEST(PositionCli, EvaluateTakesTheNoiseModelUnderTest) {
  const std::string base =
      "evaluate --seeds 1 --first-seed 7 --duration 900 --rate 12.5 --grades mems-good --quiet";
  const auto median_d2 = [](const std::string& table) {
    // The first data row's 10th cell: "| grade | current | fixes | dives | distance | RMS |
    // final | coverage | median d² |".
    std::istringstream lines(table);
    std::string line;
    std::getline(lines, line);
    std::getline(lines, line);
    std::getline(lines, line);
    std::istringstream cells(line);
    std::string cell;
    for (int i = 0; i < 10; ++i) std::getline(cells, cell, '|');
    return std::stod(cell);
  };
  std::string with_walk;
  std::string without_walk;
  ASSERT_EQ(test::run_divenav(base, &with_walk), 0) << with_walk;
  ASSERT_EQ(test::run_divenav(base + " --current-walk 0 --stride-sigma 0.05", &without_walk), 0)
      << without_walk;
  EXPECT_GT(median_d2(without_walk), 1.5 * median_d2(with_walk)) << with_walk << without_walk;
  std::string refused;
  EXPECT_NE(test::run_divenav(base + " --current-walk -1", &refused), 0);
  EXPECT_NE(refused.find("--current-walk"), std::string::npos) << refused;
}

}  // namespace
}  // namespace divenav
