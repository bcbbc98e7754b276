// The Qt Charts views (depth profile, heading comparison, sensor signals) legible at the sizes
// a user meets: each is rendered as a widget at the default view size, 1280x800 and 1600x1000,
// and at the height its dock gets in a 1280x800 and a 1600x1000 window; then every text the
// chart draws (axis labels and titles, legend entries, the chart's own captions) is collected
// from the chart's scene and checked: none covers another, none runs out of its chart, none is
// elided to "..." for want of room.
#include <gtest/gtest.h>

#include <QAbstractAxis>
#include <QChart>
#include <QTest>
#include <functional>
#include <memory>

#include "models/dive_document.hpp"
#include "models/dive_loader.hpp"
#include "models/time_cursor.hpp"
#include "support/chart_texts.hpp"
#include "support/window_fixture.hpp"
#include "views/curve_chart_view.hpp"
#include "views/depth_profile_view.hpp"
#include "views/heading_comparison_view.hpp"
#include "views/label_placer.hpp"
#include "views/signals_view.hpp"

namespace divenav::ui {
namespace {

// Widget sizes: a view on its own (640x400 is `divenav render`'s usual size, 1280x800 and
// 1600x1000 a view undocked to the whole window) and the bottom dock of the default layout in a
// 1280x800 and a 1600x1000 window (a third of the height, less its title and tabs), and a
// little more.
const QSize kSizes[] = {{640, 400},  {1280, 800}, {1600, 1000}, {1280, 210},
                        {1280, 250}, {1600, 290}, {1600, 320}};
// The depth dock in the planning mode at 1280x800: the depth profile only (the charts of the
// tabs behind it are shown one at a time there, ChartStack).
const QSize kPlanningDepthDock(1280, 170);

// The small simulated dive (600 s at 20 Hz, log and truth), processed as the window does: every
// heading method, the truth and the filtered signals are there.
std::shared_ptr<const DiveData> small_dive() {
  static const auto data =
      std::make_shared<const DiveData>(load_input(test::small_dive_log(), ProcessSettings{}));
  return data;
}

// The small dive in a document, with the time cursor over it, as the window holds them.
struct SmallDiveDocument {
  DiveDocument document;
  TimeCursor cursor;
  SmallDiveDocument() {
    document.set_data(small_dive());
    cursor.set_range(document.track().t_s.front(), document.track().t_s.back());
  }
};

using test::chart_look;
using test::chart_texts;
using test::describe;
using test::TextBox;

// Renders `widget` at every size and checks the texts of each chart it shows.
void check_every_size(QWidget& widget, const std::function<std::vector<QChartView*>()>& charts,
                      const std::string& view_name, std::size_t fewest_texts,
                      const std::vector<QSize>& extra_sizes = {}) {
  std::vector<QSize> sizes(std::begin(kSizes), std::end(kSizes));
  sizes.insert(sizes.end(), extra_sizes.begin(), extra_sizes.end());
  for (const QSize size : sizes) {
    widget.resize(size);
    widget.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&widget));
    // The charts lay out after the resize, and again after their ticks follow the new plot
    // (queued): checked once two looks 50 ms apart find the same texts (at most 2 s).
    std::vector<QString> last;
    for (int look = 0; look < 40; ++look) {
      QTest::qWait(50);
      std::vector<QString> now;
      for (QChartView* chart : charts()) {
        const std::vector<QString> look = chart_look(chart);
        now.insert(now.end(), look.begin(), look.end());
      }
      if (look > 0 && now == last) break;
      last = std::move(now);
    }
    const std::string where =
        view_name + " at " + std::to_string(size.width()) + "x" + std::to_string(size.height());
    std::size_t charts_shown = 0;
    for (QChartView* chart : charts()) {
      if (!chart->isVisible()) continue;
      ++charts_shown;
      const std::string which = where + ", " + chart->objectName().toStdString();
      const std::vector<TextBox> texts = chart_texts(chart);
      EXPECT_GE(texts.size(), fewest_texts) << which;
      const QRectF inside = QRectF(chart->rect()).adjusted(-0.5, -0.5, 0.5, 0.5);
      for (std::size_t i = 0; i < texts.size(); ++i) {
        EXPECT_FALSE(texts[i].text.contains("...") || texts[i].text.contains(QChar(0x2026)))
            << which << ": elided " << describe(texts[i]);
        EXPECT_TRUE(inside.contains(texts[i].box)) << which << ": clipped " << describe(texts[i]);
        for (std::size_t j = i + 1; j < texts.size(); ++j) {
          EXPECT_FALSE(texts[i].box.intersects(texts[j].box))
              << which << ": " << describe(texts[i]) << " covers " << describe(texts[j]);
        }
      }
    }
    EXPECT_GE(charts_shown, 1u) << where;
    if (testing::Test::HasFailure()) {
      const QString png = QString(DIVENAV_TEST_OUTPUT) + "/chart_legibility_" +
                          QString::fromStdString(view_name).replace(' ', '_') +
                          QString("_%1x%2.png").arg(size.width()).arg(size.height());
      widget.grab().save(png);
      ADD_FAILURE() << "the view as checked: " << png.toStdString();
      return;
    }
  }
}

TEST(ChartLegibility, TheDepthProfilesTextsNeitherOverlapNorAreClipped) {
  SmallDiveDocument opened;
  DiveDocument& document = opened.document;
  TimeCursor& cursor = opened.cursor;
  DepthProfileView view(&document, &cursor);
  view.setObjectName("depth_chart");
  // Axis titles, at least 3 tick labels on each of three axes, two legend entries.
  check_every_size(view, [&] { return std::vector<QChartView*>{&view}; }, "depth profile", 14,
                   {kPlanningDepthDock});
}

TEST(ChartLegibility, TheHeadingComparisonsTextsNeitherOverlapNorAreClipped) {
  SmallDiveDocument opened;
  DiveDocument& document = opened.document;
  TimeCursor& cursor = opened.cursor;
  HeadingComparisonView view(&document, &cursor);
  ASSERT_GT(view.heading_chart()->curve_count(), 4u);  // the methods and the truth
  check_every_size(
      view,
      [&] {
        return std::vector<QChartView*>{view.heading_chart(), view.residual_chart()};
      },
      "heading comparison", 10);
}

TEST(ChartLegibility, TheSignalsViewsTextsNeitherOverlapNorAreClipped) {
  SmallDiveDocument opened;
  DiveDocument& document = opened.document;
  TimeCursor& cursor = opened.cursor;
  SignalsView view(&document, &cursor);
  check_every_size(
      view,
      [&] {
        return std::vector<QChartView*>{view.axes_chart(), view.filtered_chart(),
                                        view.magnitude_chart()};
      },
      "signals", 8);
}

}  // namespace
}  // namespace divenav::ui
