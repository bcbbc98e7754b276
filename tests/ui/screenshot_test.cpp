// `divenav [FILE] --screenshot PNG`: the real window opens FILE, every view draws it, the window
// is saved at the size asked for and the program quits with 0; a file that cannot be opened
// gives a non-zero exit and the reason, and no picture.
#include <gtest/gtest.h>

#include <QImage>
#include <QSet>
#include <fstream>

#include "support/test_paths.hpp"
#include "support/window_fixture.hpp"

namespace divenav {
namespace {

TEST(Screenshot, SavesTheWindowOnceEveryViewHasDrawnTheDive) {
  const auto dir = test::scratch_dir("screenshot");
  const auto png = dir / "window.png";
  std::filesystem::remove(png);
  std::string output;
  ASSERT_EQ(test::run_divenav(test::small_dive_log().string() + " --screenshot " + png.string() +
                                  " --size 1100x800",
                              &output),
            0)
      << output;
  EXPECT_NE(output.find("every view drawn"), std::string::npos) << output;
  EXPECT_NE(output.find("longest GUI-thread stall"), std::string::npos) << output;
  const QImage image(QString::fromStdString(png.string()));
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.size(), QSize(1100, 800));
  // The 3-D view and the charts drew: the picture is far from a blank window.
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 3) {
    for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
  }
  EXPECT_GT(colours.size(), 200);
}

TEST(Screenshot, AFileThatCannotBeOpenedGivesTheReasonAndNoPicture) {
  const auto dir = test::scratch_dir("screenshot_bad");
  const auto bad = dir / "bad.csv";
  {
    std::ofstream out(bad);
    out << "# divenav-log: 1\nt,ax,ay,az,gx,gy,gz\n0,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,0\n"
           "0.02,0,zero,9.8,0,0,0\n";
  }
  const auto png = dir / "window.png";
  std::filesystem::remove(png);
  std::string output;
  EXPECT_EQ(test::run_divenav(bad.string() + " --screenshot " + png.string(), &output), 1)
      << output;
  EXPECT_NE(output.find("bad.csv:5:"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(png));
  EXPECT_EQ(
      test::run_divenav((dir / "missing.csv").string() + " --screenshot " + png.string(), &output),
      2)
      << output;
  EXPECT_NE(output.find("there is no file"), std::string::npos) << output;
}

}  // namespace
}  // namespace divenav
