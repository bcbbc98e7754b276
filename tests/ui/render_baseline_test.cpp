// `divenav render` end to end: each view of a fixed synthetic dive rendered at 320x240 without a
// window, compared with the committed baselines; the 3-D view under the test's X server, the
// 2-D views on Qt's offscreen platform (no display). Also: export from the same track, and the
// clear refusal of the 3-D view without an X server.
#include <gtest/gtest.h>

#include <QImage>
#include <fstream>

#include "support/image_compare.hpp"
#include "support/synthetic_dive.hpp"
#include "support/test_paths.hpp"
#include "track/track_io.hpp"

namespace divenav {
namespace {

// The synthetic dive (tests/ui/support) as a track.csv, made once.
const std::filesystem::path& synthetic_track_csv() {
  static const std::filesystem::path path = [] {
    const auto dir = test::scratch_dir("render_input");
    write_track_csv(dir / "track.csv", test::make_synthetic_dive());
    return dir / "track.csv";
  }();
  return path;
}

class RenderBaseline : public testing::TestWithParam<const char*> {};

TEST_P(RenderBaseline, MatchesTheCommittedPicture) {
  const std::string view = GetParam();
  const auto dir = test::scratch_dir("render_" + view);
  std::string output;
  ASSERT_EQ(test::run_divenav("render " + synthetic_track_csv().string() + " --out " +
                                  dir.string() + " --size 320x240 --cursor 600 --views " + view,
                              &output),
            0)
      << output;
  const QImage picture(QString::fromStdString((dir / (view + ".png")).string()));
  ASSERT_FALSE(picture.isNull()) << output;
  EXPECT_EQ(picture.size(), QSize(320, 240));
  const QString problem = test::check_against_baseline(
      picture, QString::fromStdString(view + ".png"), QString::fromStdString(dir.string()));
  EXPECT_TRUE(problem.isEmpty()) << problem.toStdString();
}

INSTANTIATE_TEST_SUITE_P(EveryView, RenderBaseline,
                         testing::Values("track3d", "plan", "depth", "heading", "signals",
                                         "summary"),
                         [](const auto& info) { return std::string(info.param); });

// `divenav ARGS` with DISPLAY removed from its environment, as on a server without X.
int run_without_display(const std::string& arguments, std::string* output) {
  return test::run_divenav(arguments, output, "env -u DISPLAY");
}

TEST(RenderCommand, TwoDimensionalViewsNeedNoDisplayAndTheThreeDimensionalOneSaysWhatItNeeds) {
  const auto dir = test::scratch_dir("render_no_display");
  std::string output;
  // All views by default: without DISPLAY the 2-D ones are written, the 3-D one skipped aloud.
  ASSERT_EQ(run_without_display("render " + synthetic_track_csv().string() + " --out " +
                                    dir.string() + " --size 320x240",
                                &output),
            0)
      << output;
  for (const char* view : {"plan", "depth", "heading", "signals", "summary"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string(view) + ".png"))) << view;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "track3d.png"));
  EXPECT_NE(output.find("3-D view is skipped"), std::string::npos) << output;
  // Asked for explicitly, the 3-D view is an error that says how to get it.
  EXPECT_EQ(run_without_display("render " + synthetic_track_csv().string() + " --out " +
                                    dir.string() + " --views track3d",
                                &output),
            2);
  EXPECT_NE(output.find("xvfb-run"), std::string::npos) << output;
  EXPECT_EQ(test::run_divenav("render " + synthetic_track_csv().string() + " --out " +
                                  dir.string() + " --views plan,sonar",
                              &output),
            2);
  EXPECT_NE(output.find("unknown view 'sonar'"), std::string::npos) << output;
  EXPECT_EQ(test::run_divenav("render " + synthetic_track_csv().string() + " --out " +
                                  dir.string() + " --size 10x10",
                              &output),
            2);
}

TEST(RenderCommand, ABadInputNamesFileAndLine) {
  const auto dir = test::scratch_dir("render_bad_input");
  const auto bad = dir / "track.csv";
  {
    // A good track with one number spoiled on line 5 (two comment lines, the header, rows).
    std::string text =
        format_track_csv(test::make_synthetic_dive({.rate_hz = 1.0, .duration_s = 600.0}));
    std::size_t line_start = 0;
    for (int line = 1; line < 5; ++line) line_start = text.find('\n', line_start) + 1;
    text.replace(text.find(',', line_start) + 1, 1, "x");
    std::ofstream(bad) << text;
  }
  std::string output;
  EXPECT_EQ(test::run_divenav("render " + bad.string() + " --out " + dir.string() + " --views plan",
                              &output),
            1);
  EXPECT_NE(output.find("track.csv:5:"), std::string::npos) << output;
}

}  // namespace
}  // namespace divenav

namespace divenav {
namespace {

TEST(ImageCompare, AChangedPictureFailsAndAQuantisedCopyPasses) {
  QImage picture(320, 240, QImage::Format_RGB32);
  for (int y = 0; y < picture.height(); ++y) {
    for (int x = 0; x < picture.width(); ++x)
      picture.setPixel(x, y, qRgb(x % 256, y, (x * y) % 256));
  }
  const QImage quantised = picture.convertToFormat(QImage::Format_Indexed8, Qt::ThresholdDither);
  EXPECT_LE(test::compare_images(quantised, picture).differing_fraction, 0.01);
  QImage changed = picture.copy();
  for (int y = 100; y < 130; ++y) {
    for (int x = 100; x < 130; ++x)
      changed.setPixel(x, y, qRgb(255, 255, 255) ^ changed.pixel(x, y));
  }
  const auto difference = test::compare_images(changed, picture);
  EXPECT_GT(difference.differing_fraction, 0.01);  // 900 of 76,800 pixels: 1.2%
  EXPECT_FALSE(test::compare_images(picture.scaled(160, 120), picture).same_size);
}

}  // namespace
}  // namespace divenav
