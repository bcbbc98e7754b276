// The 3-D view inside the Qt window: it draws the track, a drag rotates the camera, a click moves
// the time cursor, and the level of detail bounds what is drawn while interacting.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <cstdio>

#include "models/colour_scheme.hpp"
#include "models/dive_document.hpp"
#include "models/series_sampling.hpp"
#include "models/time_cursor.hpp"
#include "support/image_checks.hpp"
#include "support/synthetic_dive.hpp"
#include "views/track_3d_view.hpp"
#include "vtk/vtk_view_widget.hpp"

namespace divenav::ui {
namespace {

std::shared_ptr<const DiveData> synthetic_data() {
  auto data = std::make_shared<DiveData>();
  data->track = test::make_synthetic_dive();
  data->title = "synthetic";
  return data;
}

QColor qcolor(Rgb c) {
  return QColor(c.r, c.g, c.b);
}

struct Fixture {
  DiveDocument document;
  TimeCursor cursor;
  Track3dView view{&document, &cursor};
  explicit Fixture(std::shared_ptr<const DiveData> data = synthetic_data()) {
    document.set_data(std::move(data));
    cursor.set_range(document.track().t_s.front(), document.track().t_s.back());
    view.resize(800, 600);
    view.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&view));
    QTest::qWait(50);
  }
  QImage frame() { return view.vtk_widget()->grabFramebuffer(); }
};

TEST(Track3dView, DrawsTheTrackInModeColours) {
  Fixture f;
  const QImage image = f.frame();
  image.save(QString(DIVENAV_TEST_OUTPUT) + "/track_3d_view.png");
  ASSERT_FALSE(image.isNull());
  EXPECT_GT(test::distinct_colours(image), 30);
  EXPECT_GT(test::count_pixels_near(image, qcolor(mode_colour(MotionMode::kick)), 30), 200);
  EXPECT_GT(test::count_pixels_near(image, qcolor(mode_colour(MotionMode::glide)), 30), 200);
  EXPECT_GT(test::count_pixels_near(image, qcolor(entry_colour()), 30), 20);
}

TEST(Track3dView, MouseDragRotatesTheCamera) {
  Fixture f;
  const CameraPose before = f.view.scene().camera_pose();
  VtkViewWidget* widget = f.view.vtk_widget();
  QTest::mousePress(widget, Qt::LeftButton, {}, QPoint(300, 300));
  for (int step = 1; step <= 10; ++step) {
    QTest::mouseMove(widget, QPoint(300 + 15 * step, 300 + 5 * step));
  }
  EXPECT_TRUE(f.view.scene().interactive());
  QTest::mouseRelease(widget, Qt::LeftButton, {}, QPoint(450, 350));
  const CameraPose after = f.view.scene().camera_pose();
  const Eigen::Vector3d view_before = before.position - before.focal_point;
  const Eigen::Vector3d view_after = after.position - after.focal_point;
  const double angle_deg =
      std::acos(view_before.normalized().dot(view_after.normalized())) * 180 / M_PI;
  EXPECT_GT(angle_deg, 10.0);
  EXPECT_NEAR(view_before.norm(), view_after.norm(),
              1e-6 * view_before.norm());  // rotation, not zoom
}

}  // namespace
}  // namespace divenav::ui

namespace divenav::ui {
namespace {

TEST(Track3dView, InteractionDrawsAtScreenResolutionThenSettlesToFullDetail) {
  Fixture f;
  const std::size_t full = f.view.scene().drawn_point_count();
  EXPECT_EQ(full, f.document.track().size());
  VtkViewWidget* widget = f.view.vtk_widget();
  QTest::mousePress(widget, Qt::LeftButton, {}, QPoint(300, 300));
  QTest::mouseMove(widget, QPoint(340, 310));
  const std::size_t interactive = f.view.scene().drawn_point_count();
  EXPECT_LT(interactive, full / 4);
  EXPECT_GT(interactive, 50u);
  QTest::mouseRelease(widget, Qt::LeftButton, {}, QPoint(340, 310));
  QTRY_COMPARE_WITH_TIMEOUT(f.view.scene().drawn_point_count(), full, 2000);
}

TEST(Track3dView, ClickOnTheTrackMovesTheTimeCursorAndColouringChangesThePicture) {
  Fixture f;
  const Track& track = f.document.track();
  // Put the cursor far from the exit, then click on the exit marker's screen position.
  f.cursor.set_time_s(track.t_s.front());
  const auto exit_index = track.size() - 1;
  auto& scene = f.view.scene();
  const auto exit_display = scene.display_position(exit_index);
  ASSERT_TRUE(exit_display.has_value());
  const double ratio = f.view.vtk_widget()->devicePixelRatioF();
  const std::optional<QPoint> exit_px =
      QPoint(static_cast<int>(exit_display->x() / ratio),
             f.view.vtk_widget()->height() - 1 - static_cast<int>(exit_display->y() / ratio));
  ASSERT_TRUE(exit_px.has_value());
  QTest::mouseClick(f.view.vtk_widget(), Qt::LeftButton, {}, *exit_px);
  // The diver floats at the exit for a while: any sample drawn under the click is right.
  const auto picked = scene.display_position(nearest_index(track.t_s, f.cursor.time_s()));
  ASSERT_TRUE(picked.has_value());
  EXPECT_LT((*picked - *exit_display).norm(), 3.0 * ratio);
  EXPECT_GT(f.cursor.time_s(), track.t_s.back() - 60.0);

  const QImage by_mode = f.frame();
  f.view.set_colouring(TrackColouring::uncertainty);
  QTest::qWait(50);
  const QImage by_uncertainty = f.frame();
  EXPECT_EQ(test::count_pixels_near(by_uncertainty, qcolor(mode_colour(MotionMode::kick)), 20), 0);
  EXPECT_GT(test::count_pixels_near(by_uncertainty, qcolor(sequential_colour(0.0)), 30), 50);
  EXPECT_NE(by_mode, by_uncertainty);
}

// The angle a drag turns the camera through, from press to release.
double drag_angle_deg(Fixture& f, bool reduce_resolution, QSize* size_while_dragging) {
  VtkViewWidget* widget = f.view.vtk_widget();
  widget->set_reduce_resolution_while_dragging(reduce_resolution);
  const CameraPose before = f.view.scene().camera_pose();
  QTest::mousePress(widget, Qt::LeftButton, {}, QPoint(300, 300));
  for (int step = 1; step <= 8; ++step) QTest::mouseMove(widget, QPoint(300 + 10 * step, 300));
  *size_while_dragging = widget->render_size_px();
  QTest::mouseRelease(widget, Qt::LeftButton, {}, QPoint(380, 300));
  const CameraPose after = f.view.scene().camera_pose();
  const Eigen::Vector3d a = (before.position - before.focal_point).normalized();
  const Eigen::Vector3d b = (after.position - after.focal_point).normalized();
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180 / M_PI;
}

TEST(Track3dView, DraggingRendersFewerPixelsWithoutChangingHowFarTheCameraTurns) {
  Fixture reduced;
  const double ratio = reduced.view.vtk_widget()->devicePixelRatioF();
  const QSize full_px = reduced.view.vtk_widget()->size() * ratio;
  QSize dragging_px;
  const double reduced_deg = drag_angle_deg(reduced, true, &dragging_px);
  EXPECT_LE(dragging_px.width() * dragging_px.height(), VtkViewWidget::kInteractivePixelBudget);
  EXPECT_GT(dragging_px.width(), full_px.width() / 3);
  EXPECT_EQ(reduced.view.vtk_widget()->render_size_px(), full_px);  // full again on release

  Fixture plain;
  QSize plain_px;
  const double plain_deg = drag_angle_deg(plain, false, &plain_px);
  EXPECT_EQ(plain_px, full_px);
  EXPECT_GT(plain_deg, 5.0);
  EXPECT_NEAR(reduced_deg, plain_deg, 0.1 * plain_deg);  // no jump when the scale changes
}

TEST(Track3dView, ALongTracksStillPictureIsSimplifiedToAQuarterPixelAndLooksTheSame) {
  test::SyntheticDiveSettings long_dive;
  long_dive.rate_hz = 50.0;  // 75,001 samples: above kSimplifyStillAbovePoints
  auto data = std::make_shared<DiveData>();
  data->track = test::make_synthetic_dive(long_dive);
  ASSERT_GT(data->track.size(), TrackScene::kSimplifyStillAbovePoints);
  Fixture f(data);
  const QImage simplified = f.frame();
  const std::size_t drawn = f.view.scene().drawn_point_count();
  EXPECT_LT(drawn, data->track.size() / 4);
  EXPECT_GT(drawn, 200u);

  f.view.scene().set_simplify_still_picture(false);
  f.view.vtk_widget()->request_render();
  const QImage every_sample = f.frame();
  EXPECT_EQ(f.view.scene().drawn_point_count(), data->track.size());
  ASSERT_EQ(simplified.size(), every_sample.size());
  long differing = 0;
  for (int y = 0; y < simplified.height(); ++y) {
    for (int x = 0; x < simplified.width(); ++x)
      differing += simplified.pixel(x, y) != every_sample.pixel(x, y);
  }
  std::printf("still picture: %zu of %zu samples drawn, %ld pixels differ\n", drawn,
              data->track.size(), differing);
  // A quarter-pixel simplification moves a line's rasterised pixels here and there, no more.
  EXPECT_LT(differing, simplified.width() * simplified.height() / 500)
      << differing << " pixels differ";
}

}  // namespace
}  // namespace divenav::ui
