// Issue 14's slow log through the command line: processed with a warning that says what 1 Hz
// allows, exit 0 — not an internal filter message with the usage text and exit 2.
#include <gtest/gtest.h>

#include "io/file_text.hpp"
#include "support/test_paths.hpp"
#include "track/track_io.hpp"

namespace divenav {
namespace {

TEST(MalformedCli, AOneHertzLogIsProcessedWithAWarningAboutWhatTheRateAllows) {
  const auto dir = test::scratch_dir("cli_one_hz");
  std::string output;
  ASSERT_EQ(
      test::run_divenav(
          "simulate --scenario straight --rate 1 --duration 120 --seed 2 --out " + dir.string(),
          &output),
      0)
      << output;
  EXPECT_EQ(test::run_divenav("process " + (dir / "log.csv").string() + " --out " + dir.string(),
                              &output),
            0)
      << output;
  EXPECT_NE(output.find("samples at 1 Hz, too slowly for motion modes and fin kicks"),
            std::string::npos)
      << output;
  EXPECT_EQ(output.find("usage:"), std::string::npos) << output;
  const Track track = read_track_csv(dir / "track.csv");
  EXPECT_GE(track.size(), 120u);
  EXPECT_NE(read_file_text(dir / "summary.json").find("too slowly"), std::string::npos);
}

}  // namespace
}  // namespace divenav
