// `divenav [FILE] --screenshot PNG`: the real window opens FILE, every view draws it, the window
// is saved at the size asked for and the program quits with 0; a file that cannot be opened
// gives a non-zero exit and the reason, and no picture.
#include <gtest/gtest.h>

#include <QImage>
#include <QSet>
#include <QSignalSpy>
#include <QTest>
#include <fstream>

#include "main_window.hpp"
#include "support/image_compare.hpp"
#include "support/test_paths.hpp"
#include "support/window_fixture.hpp"
#include "views/depth_profile_view.hpp"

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

// The picture is of the window as it settles, not of a transitional state: the same window
// opened here and looked at a second after loading shows the depth chart as `--screenshot`
// saved it. The depth chart re-scales its ticks in a queued call after the layout that gave its
// plot the dock's height; the picture used to be taken in a nested event loop run from inside
// the queued call that found the views drawn, which did not run that re-scale (only timers
// fired), so the ticks chosen for the plot before the dock was sized were saved, elided to "…"
// on the demo at 1600x1000 (issue 12).
TEST(Screenshot, ShowsTheDepthChartAsTheWindowSettlesOnIt) {
  const auto dir = test::scratch_dir("screenshot_settled");
  const auto png = dir / "window.png";
  std::filesystem::remove(png);
  std::string output;
  ASSERT_EQ(test::run_divenav("--screenshot " + png.string() + " --size 1600x1000", &output), 0)
      << output;
  const QImage saved(QString::fromStdString(png.string()));
  ASSERT_EQ(saved.size(), QSize(1600, 1000));

  ui::MainWindow window(nullptr, ui::MainWindow::Layout::fresh);
  window.resize(1600, 1000);
  window.show();
  QSignalSpy loaded(&window, &ui::MainWindow::load_finished);
  window.open_demo();
  ASSERT_TRUE(loaded.wait(90000));
  ASSERT_TRUE(loaded.first().first().toBool());
  QTest::qWait(1000);
  const QWidget* depth = window.depth_profile_view();
  const QRect where(depth->mapTo(&window, QPoint(0, 0)), depth->size());
  const QImage settled = window.grab(where).toImage().convertToFormat(QImage::Format_RGB32);
  const QImage in_picture = saved.copy(where).convertToFormat(QImage::Format_RGB32);
  const test::ImageDifference difference = test::compare_images(in_picture, settled);
  if (difference.differing_fraction > 0.005) {
    in_picture.save(QString::fromStdString((dir / "depth_in_picture.png").string()));
    settled.save(QString::fromStdString((dir / "depth_settled.png").string()));
  }
  EXPECT_LE(difference.differing_fraction, 0.005)
      << "the depth chart in the picture is not the settled one; both are in " << dir;
}

}  // namespace
}  // namespace divenav
