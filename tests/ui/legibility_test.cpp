// Every view legible at the sizes a user meets (a docked panel, the default window, 1280x800):
// no text box covers another, the summary's rows keep their own height, the plan's legend stays
// off the map and its first fit uses the panel, the 3-D caption and legend have their own frame,
// and an empty view shows its reason without made-up axes.
#include <gtest/gtest.h>

#include <QAbstractAxis>
#include <QChart>
#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QScrollBar>
#include <QTest>

#include "geo/georeference.hpp"
#include "models/dive_document.hpp"
#include "models/dive_loader.hpp"
#include "models/time_cursor.hpp"
#include "models/view_preparation.hpp"
#include "render/view_pictures.hpp"
#include "support/synthetic_dive.hpp"
#include "views/depth_profile_view.hpp"
#include "views/label_placer.hpp"
#include "views/plan_painter.hpp"
#include "views/summary_panel.hpp"
#include "views/whole_row_scroll_area.hpp"

namespace divenav::ui {
namespace {

// The last two: the plan's dock in a 1280x800 and a 1600x1000 window (wide and short).
const QSize kSizes[] = {{320, 240},  {480, 520}, {640, 360}, {1000, 800},
                        {1280, 800}, {460, 250}, {575, 300}};

// The synthetic dive with a log that holds two surface GPS fixes (at the entry and the exit),
// so the plan has every kind of label.
std::shared_ptr<const DiveData> dive_with_fixes() {
  auto data = std::make_shared<DiveData>();
  data->track = test::make_synthetic_dive();
  data->title = "synthetic dive with a long title to wrap in a narrow summary panel";
  auto log = std::make_shared<SensorLog>();
  const Georeference geo(data->track.origin->lat_deg, data->track.origin->lon_deg);
  for (const std::size_t i : {std::size_t{0}, data->track.size() - 1}) {
    const Eigen::Vector3d& p = data->track.position_enu_m[i];
    const LatLon at = geo.to_lat_lon(p.x(), p.y());
    log->fixes.push_back({data->track.t_s[i], at.lat_deg, at.lon_deg, 3.0});
  }
  data->log = log;
  complete_dive_data(*data);
  return data;
}

TEST(Legibility, PlanLabelsNeverOverlapAndTheLegendStaysOffTheMap) {
  const auto data = dive_with_fixes();
  const auto views = prepare_views(*data);
  for (const bool lat_lon : {false, true}) {
    PlanStyle style;
    style.lat_lon_grid = lat_lon;
    for (const QSize size : kSizes) {
      QImage image(size, QImage::Format_RGB32);
      QPainter painter(&image);
      const PlanLayout layout =
          plan_layout(QRectF(QPointF(0, 0), size), *data, style, painter.font());
      const PlanFrame frame = fit_plan_frame(views->plan, layout.map);
      const std::vector<QRectF> boxes =
          paint_plan(painter, layout, frame, *data, style, data->track.t_s[data->track.size() / 2]);
      painter.end();
      const std::string where = std::to_string(size.width()) + "x" + std::to_string(size.height()) +
                                (lat_lon ? " lat/lon" : "");
      // Entry, Exit, two fixes, the scale bar, N and at least one grid label each way.
      EXPECT_GE(boxes.size(), 9u) << where;
      EXPECT_FALSE(any_overlap(boxes)) << where;
      EXPECT_FALSE(layout.legend.intersects(layout.map)) << where;
      for (const QRectF& box : boxes) {
        EXPECT_TRUE(QRectF(QPointF(0, 0), size).contains(box)) << where;
      }
      // The first fit uses the panel: the track spans most of the map one way or the other (the
      // rest is room for its ellipses, at most a tenth of its size on each side, and the edge).
      const PlanExtent& extent = views->plan;
      const Eigen::Vector2d span = extent.high_en_m - extent.low_en_m;
      const double used = std::max(span.x() / frame.metres_per_px / layout.map.width(),
                                   span.y() / frame.metres_per_px / layout.map.height());
      EXPECT_GT(used, 0.68) << where;
    }
  }
}

TEST(Legibility, SummaryRowsKeepTheirHeightAtEverySize) {
  DiveDocument document;
  document.set_data(dive_with_fixes());
  SummaryPanel panel(&document);
  for (const QSize size : {QSize(260, 200), QSize(480, 260), QSize(480, 520)}) {
    panel.resize(size);
    panel.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
    QTest::qWait(30);
    std::vector<QRectF> boxes;
    for (const QLabel* label : panel.labels()) {
      if (!label->isVisible() || label->text().isEmpty()) continue;
      const int needed =
          label->wordWrap() ? label->heightForWidth(label->width()) : label->sizeHint().height();
      EXPECT_GE(label->height(), needed - 1) << label->text().toStdString();  // not clipped
      boxes.emplace_back(label->mapTo(&panel, QPoint(0, 0)), QSizeF(label->size()));
    }
    EXPECT_GT(boxes.size(), 8u);
    EXPECT_FALSE(any_overlap(boxes)) << size.width() << "x" << size.height();
  }
}

// A Summary dock shorter than its figures (as at 1280x800 on the demo) scrolls, and shows only
// whole rows wherever it is scrolled to: each label is either entirely in the visible part or
// not in it at all (the last row used to be cut at the dock's bottom edge).
TEST(Legibility, ASummaryThatScrollsShowsOnlyWholeRows) {
  DiveDocument document;
  document.set_data(dive_with_fixes());
  SummaryPanel panel(&document);
  auto* scroll = panel.findChild<WholeRowScrollArea*>("summary_scroll");
  ASSERT_NE(scroll, nullptr);
  for (const QSize size : {QSize(470, 90), QSize(470, 125), QSize(300, 160)}) {
    panel.resize(size);
    panel.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
    QTest::qWait(30);
    QScrollBar* bar = scroll->verticalScrollBar();
    ASSERT_GT(bar->maximum(), 0) << "the figures fit: nothing to check";
    for (const int asked : {0, bar->singleStep(), bar->maximum() / 2, bar->maximum()}) {
      bar->setValue(asked);
      QTest::qWait(10);
      const QRect shown = scroll->viewport()->rect();
      int whole = 0;
      for (const QLabel* label : panel.labels()) {
        if (!label->isVisible() || label->text().isEmpty()) continue;
        const QRect box(label->mapTo(scroll->viewport(), QPoint(0, 0)), label->size());
        if (!box.intersects(shown)) continue;
        EXPECT_TRUE(shown.contains(box))
            << size.width() << "x" << size.height() << " scrolled to " << bar->value() << ": '"
            << label->text().toStdString() << "' is cut (" << box.top() << " to " << box.bottom()
            << " in a view of " << shown.height() << ")";
        ++whole;
      }
      EXPECT_GE(whole, 2) << size.width() << "x" << size.height();
    }
  }
}

TEST(Legibility, AnEmptyDepthChartShowsItsReasonAndNoAxes) {
  DiveDocument document;
  TimeCursor cursor;
  DepthProfileView view(&document, &cursor);
  EXPECT_FALSE(view.unavailable_message().isEmpty());
  for (QAbstractAxis* axis : view.chart()->axes()) EXPECT_FALSE(axis->isVisible());
  document.set_data(dive_with_fixes());
  EXPECT_TRUE(view.unavailable_message().isEmpty());
  EXPECT_TRUE(view.chart()->axes(Qt::Horizontal).first()->isVisible());
}

// The 3-D picture draws its caption and legend in their own frame (renderers of their own,
// so nothing the scene draws, axis labels or markers, can reach them), and the caption fits
// its strip at every size instead of running off the edge.
TEST(Legibility, TheThreeDimensionalCaptionAndLegendHaveTheirOwnFrame) {
  const auto data = dive_with_fixes();
  for (const QSize size : {QSize(640, 360), QSize(1000, 800), QSize(1280, 800)}) {
    const ThreeDimensionalLayout layout = lay_out_3d_view(data, size);
    const auto& text = layout.caption_text_px;
    const auto& strip = layout.caption_strip_px;
    const std::string where = std::to_string(size.width()) + "x" + std::to_string(size.height());
    EXPECT_GT(text[1] - text[0], 100.0) << where;  // there is a caption
    EXPECT_GE(text[0], strip[0]) << where;
    EXPECT_LE(text[1], strip[1]) << where;
    EXPECT_GE(text[2], strip[2]) << where;
    EXPECT_LE(text[3], strip[3]) << where;
    EXPECT_LE(layout.scene_px[3], strip[2] + 0.5) << where;                    // below the strip
    EXPECT_LE(layout.scene_px[1], layout.legend_column_px[0] + 0.5) << where;  // left of the legend
    EXPECT_GT(layout.scene_px[1] - layout.scene_px[0], 0.6 * size.width()) << where;
  }
}

}  // namespace
}  // namespace divenav::ui
