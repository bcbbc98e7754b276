// The window as a diver uses it: the demo opens, every view draws the dive, the time cursor is
// shared by all views, a bad file shows its error and the window stays usable, sessions
// round-trip, loading can be cancelled, play replays the dive.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QSignalSpy>
#include <QTest>
#include <QUrl>
#include <fstream>

#include "main_window.hpp"
#include "models/colour_scheme.hpp"
#include "models/dive_document.hpp"
#include "models/series_sampling.hpp"
#include "models/time_cursor.hpp"
#include "support/image_checks.hpp"
#include "support/test_paths.hpp"
#include "support/window_fixture.hpp"
#include "views/curve_chart_view.hpp"
#include "views/depth_profile_view.hpp"
#include "views/heading_comparison_view.hpp"
#include "views/plan_view.hpp"
#include "views/signals_view.hpp"
#include "views/summary_panel.hpp"
#include "views/timeline_bar.hpp"
#include "views/track_3d_view.hpp"
#include "vtk/vtk_view_widget.hpp"

namespace divenav::ui {
namespace {

QColor qcolor(Rgb c) {
  return QColor(c.r, c.g, c.b);
}
QImage grab(QWidget* widget) {
  return widget->grab().toImage();
}

TEST(MainWindow, OpensTheDemoDiveAndEveryViewDrawsIt) {
  MainWindow window;
  ASSERT_TRUE(test::open_and_wait(window, ""));
  const DiveData& data = *window.document()->data();
  EXPECT_EQ(data.kind, InputKind::demo);
  EXPECT_GT(data.track.size(), 100000u);  // a 100 Hz dive of over half an hour
  EXPECT_TRUE(window.windowTitle().contains("Demo dive"));
  ASSERT_TRUE(data.truth);

  const QString out = QString(DIVENAV_TEST_OUTPUT) + "/window_";
  const QImage track_3d = window.track_3d_view()->vtk_widget()->grabFramebuffer();
  track_3d.save(out + "3d.png");
  EXPECT_GT(test::distinct_colours(track_3d), 40);
  EXPECT_GT(test::count_pixels_near(track_3d, qcolor(mode_colour(MotionMode::kick)), 30), 300);

  const QImage plan = grab(window.plan_view()->canvas());
  plan.save(out + "plan.png");
  EXPECT_GT(test::count_pixels_near(plan, QColor(25, 55, 110), 30), 300);  // the track
  EXPECT_GT(test::count_pixels_near(plan, qcolor(entry_colour()), 20), 30);
  EXPECT_GT(test::count_pixels_near(plan, qcolor(cursor_colour()), 30), 20);

  const QImage depth = grab(window.depth_profile_view());
  depth.save(out + "depth.png");
  EXPECT_GT(test::count_pixels_near(depth, QColor(20, 60, 130), 25), 300);  // the depth line

  // The bottom docks are tabbed: bring each to the front before grabbing it.
  window.findChild<QDockWidget*>("heading_dock")->raise();
  QTest::qWait(100);
  const QImage heading = grab(window.heading_view()->heading_chart());
  heading.save(out + "heading.png");
  long method_pixels = 0;  // the six methods' colours (they overlay closely)
  for (const QColor colour : {QColor(230, 159, 0), QColor(86, 180, 233), QColor(0, 158, 115),
                              QColor(213, 94, 0), QColor(204, 121, 167), QColor(0, 114, 178)}) {
    method_pixels += test::count_pixels_near(heading, colour, 25);
  }
  EXPECT_GT(method_pixels, 200);  // mostly under the truth's dashes at this zoom
  EXPECT_GT(test::count_pixels_near(heading, QColor(20, 20, 20), 25), 500);  // the truth
  // Every method of the orientation suite, each against the simulator's truth.
  EXPECT_EQ(window.heading_view()->heading_chart()->curve_count(), 7u);
  EXPECT_EQ(window.heading_view()->residual_chart()->curve_count(), 6u);
  window.findChild<QDockWidget*>("signals_dock")->raise();
  QTest::qWait(100);
  const QImage signal = grab(window.signals_view()->axes_chart());
  signal.save(out + "signals.png");
  EXPECT_GT(test::count_pixels_near(signal, QColor(214, 39, 40), 30), 40);  // ax (a short dock)

  window.findChild<QDockWidget*>("depth_dock")->raise();
  QTest::qWait(100);
  window.grab().save(out + "full.png");  // for a person to look at
  const QString summary = window.summary_panel()->text();
  EXPECT_TRUE(summary.contains("Maximum depth:")) << summary.toStdString();
  EXPECT_TRUE(summary.contains("Fin kicks: " + QString::number(data.summary->kicks)));
}

TEST(MainWindow, TheTimeCursorIsSharedByEveryView) {
  MainWindow window;
  ASSERT_TRUE(test::open_and_wait(window, test::small_dive_log().string()));
  const Track& track = window.document()->track();
  TimeCursor* cursor = window.time_cursor();

  // A click in the depth profile, 3/4 of the way along its plot, moves the cursor there ...
  DepthProfileView* depth = window.depth_profile_view();
  const QRectF plot = depth->chart()->plotArea();
  const QPointF target_scene(plot.left() + 0.75 * plot.width(), plot.center().y());
  const QPoint target = depth->mapFromScene(target_scene);
  QTest::mouseClick(depth->viewport(), Qt::LeftButton, {}, target);
  const double expected_s = depth->time_at_scene_x(target_scene.x());
  EXPECT_NEAR(cursor->time_s(), expected_s, 2.0);
  EXPECT_GT(cursor->time_s(), track.t_s.front() + 0.6 * (track.t_s.back() - track.t_s.front()));

  // ... and every other view follows: the 3-D glyph, the plan view, the timeline.
  const std::size_t index = nearest_index(track.t_s, cursor->time_s());
  const auto glyph = window.track_3d_view()->scene().display_position(index);
  ASSERT_TRUE(glyph.has_value());
  QTest::qWait(50);
  const QImage frame = window.track_3d_view()->vtk_widget()->grabFramebuffer();
  const int gx = static_cast<int>(glyph->x());
  const int gy = frame.height() - 1 - static_cast<int>(glyph->y());
  const QImage around_glyph = frame.copy(gx - 12, gy - 12, 25, 25);
  EXPECT_GT(test::count_pixels_near(around_glyph, qcolor(cursor_colour()), 60), 10);

  PlanCanvas* plan = window.plan_view()->canvas();
  const QPointF on_plan = plan->frame().to_screen(track.position_enu_m[index].head<2>());
  const QImage plan_image =
      grab(plan).copy(static_cast<int>(on_plan.x()) - 8, static_cast<int>(on_plan.y()) - 8, 17, 17);
  EXPECT_GT(test::count_pixels_near(plan_image, qcolor(cursor_colour()), 40), 10);
  const QString clock = window.timeline()->position_text();
  EXPECT_TRUE(clock.contains(QString::number(track.depth_m[index], 'f', 1))) << clock.toStdString();

  // A click on the plan moves it back, and the depth profile's cursor line follows.
  const std::size_t early = track.size() / 5;
  const QPointF early_px = plan->frame().to_screen(track.position_enu_m[early].head<2>());
  QTest::mouseClick(plan, Qt::LeftButton, {}, early_px.toPoint());
  EXPECT_LT(cursor->time_s(), expected_s);
  const auto picked = nearest_index(track.t_s, cursor->time_s());
  const QPointF picked_px = plan->frame().to_screen(track.position_enu_m[picked].head<2>());
  EXPECT_LT(std::hypot(picked_px.x() - early_px.x(), picked_px.y() - early_px.y()), 3.0);
  QTest::qWait(30);
  const QImage depth_image = grab(depth->viewport());
  const int line_x = depth->mapFromScene(QPointF(depth->scene_x_of(cursor->time_s()), 0)).x();
  const QImage column = depth_image.copy(line_x - 1, static_cast<int>(plot.top()) + 30, 3,
                                         static_cast<int>(plot.height()) - 60);
  EXPECT_GT(test::count_pixels_near(column, qcolor(cursor_colour()), 50), column.height() / 2);
}

// The heading comparison and signals views sit behind the depth profile's tab: they take the
// dive when the user brings them up, not in the slot in which the window takes it (most of that
// slot's time on the GUI thread was theirs).
TEST(MainWindow, ViewsBehindATabTakeTheDiveWhenBroughtUp) {
  MainWindow window(nullptr, MainWindow::Layout::fresh);
  ASSERT_TRUE(test::open_and_wait(window, test::small_dive_log().string()));
  ASSERT_TRUE(window.heading_view()->visibleRegion().isEmpty());  // behind the tab
  EXPECT_EQ(window.heading_view()->heading_chart()->curve_count(), 0u);
  EXPECT_EQ(window.signals_view()->axes_chart()->curve_count(), 0u);
  window.findChild<QDockWidget*>("heading_dock")->raise();
  QTest::qWait(50);
  EXPECT_EQ(window.heading_view()->heading_chart()->curve_count(), 7u);
  window.findChild<QDockWidget*>("signals_dock")->raise();
  QTest::qWait(50);
  EXPECT_GE(window.signals_view()->axes_chart()->curve_count(), 3u);
  // Shown views follow the next dive at once.
  ASSERT_TRUE(test::open_and_wait(window, test::small_dive_log().string()));
  EXPECT_GE(window.signals_view()->axes_chart()->curve_count(), 3u);
}

TEST(MainWindow, ABadFileShowsWhereItIsWrongAndTheWindowStaysUsable) {
  MainWindow window;
  ASSERT_TRUE(test::open_and_wait(window, test::small_dive_log().string()));
  const std::size_t rows_before = window.document()->track().size();
  const auto dir = test::scratch_dir("ui_bad_file");
  const auto bad = dir / "bad.csv";
  {
    std::ofstream out(bad);
    out << "# divenav-log: 1\nt,ax,ay,az,gx,gy,gz\n0,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,0\n"
           "0.02,0,zero,9.8,0,0,0\n";
  }
  EXPECT_FALSE(test::open_and_wait(window, bad.string()));
  QMessageBox* dialog = window.error_dialog();
  ASSERT_NE(dialog, nullptr);
  EXPECT_TRUE(dialog->isVisible());
  EXPECT_TRUE(dialog->text().contains("bad.csv:5:")) << dialog->text().toStdString();
  EXPECT_EQ(window.document()->track().size(), rows_before);  // the previous dive stays
  // The dialog is not modal to the application: the window still answers, and can open again.
  dialog->button(QMessageBox::Ok)->click();
  QTRY_VERIFY(window.error_dialog() == nullptr);
  window.time_cursor()->set_time_s(100.0);
  EXPECT_NEAR(window.time_cursor()->time_s(), 100.0, 1e-9);
  const auto track_dir = test::small_dive_log().parent_path();
  std::string output;
  ASSERT_EQ(test::run_divenav("process " + test::small_dive_log().string() + " --quiet --out " +
                                  track_dir.string(),
                              &output),
            0)
      << output;
  ASSERT_TRUE(test::open_and_wait(window, (track_dir / "track.csv").string()));
  EXPECT_EQ(window.document()->data()->kind, InputKind::track_csv);
  EXPECT_FALSE(window.document()->data()->summary_from_track_only);  // summary.json beside it
}

TEST(MainWindow, ASessionSavesAtomicallyAndReopensAsItWasLeft) {
  const auto dir = test::scratch_dir("ui_session");
  const auto session = dir / "dive.divenav";
  const auto log_bytes = std::filesystem::file_size(test::small_dive_log());
  const auto log_time = std::filesystem::last_write_time(test::small_dive_log());
  std::size_t rows = 0;
  {
    MainWindow window;
    ASSERT_TRUE(test::open_and_wait(window, test::small_dive_log().string()));
    rows = window.document()->track().size();
    window.track_3d_view()->set_colouring(TrackColouring::speed);
    window.plan_view()->set_ellipse_spacing_s(30.0);
    window.time_cursor()->set_time_s(200.0);
    EXPECT_TRUE(window.windowTitle().contains("[*]") || window.isWindowModified());
    window.save_session_to(QString::fromStdString(session.string()));
  }
  EXPECT_TRUE(std::filesystem::exists(session));
  EXPECT_FALSE(std::filesystem::exists(session.string() + ".tmp"));
  EXPECT_EQ(std::filesystem::file_size(test::small_dive_log()), log_bytes);  // input untouched
  EXPECT_EQ(std::filesystem::last_write_time(test::small_dive_log()), log_time);
  MainWindow reopened;
  ASSERT_TRUE(test::open_and_wait(reopened, session.string()));
  EXPECT_EQ(reopened.document()->track().size(), rows);
  EXPECT_EQ(reopened.track_3d_view()->colouring(), TrackColouring::speed);
  EXPECT_DOUBLE_EQ(reopened.plan_view()->canvas()->style().ellipse_spacing_s, 30.0);
  EXPECT_NEAR(reopened.time_cursor()->time_s(), 200.0, 1e-6);
  EXPECT_TRUE(reopened.document()->data()->log != nullptr);  // the log was found again
  EXPECT_TRUE(reopened.document()->data()->truth != nullptr);
}

TEST(MainWindow, LoadingCanBeCancelledAndPlayReplaysTheDive) {
  MainWindow window;
  ASSERT_TRUE(test::open_and_wait(window, test::small_dive_log().string()));
  const std::size_t rows = window.document()->track().size();
  QSignalSpy finished(&window, &MainWindow::load_finished);
  window.open_demo();
  EXPECT_TRUE(window.busy());
  window.cancel_loading();
  ASSERT_TRUE(finished.wait(60000));
  EXPECT_FALSE(finished.first().first().toBool());
  EXPECT_EQ(window.document()->track().size(), rows);  // nothing replaced
  EXPECT_EQ(window.error_dialog(), nullptr);           // a cancel is not an error

  TimeCursor* cursor = window.time_cursor();
  cursor->set_time_s(cursor->start_s());
  auto* play = window.timeline()->findChild<QWidget*>("play");
  ASSERT_NE(play, nullptr);
  QTest::mouseClick(play, Qt::LeftButton);
  EXPECT_TRUE(window.timeline()->playing());
  QTest::qWait(400);
  // 30x: about 12 s of dive in 0.4 s of wall clock, however slow the redraws are.
  EXPECT_GT(cursor->time_s(), cursor->start_s() + 6.0);
  // Space is the window's play/pause shortcut (the window must be the active one).
  // Without a window manager X focus may not follow; Qt's own notion of the active window is
  // what its shortcut map checks.
  window.activateWindow();
  QApplication::setActiveWindow(&window);
  (void)QTest::qWaitForWindowActive(&window, 2000);
  QTest::keyClick(window.track_3d_view(), Qt::Key_Space);
  EXPECT_FALSE(window.timeline()->playing());
}

}  // namespace
}  // namespace divenav::ui

namespace divenav::ui {
namespace {

TEST(MainWindow, ADroppedFileIsOpened) {
  MainWindow window;
  window.resize(1200, 800);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(QString::fromStdString(test::small_dive_log().string()))});
  QDragEnterEvent enter(QPoint(300, 300), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &enter);
  EXPECT_TRUE(enter.isAccepted());
  QSignalSpy finished(&window, &MainWindow::load_finished);
  QDropEvent drop(QPointF(300, 300), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &drop);
  ASSERT_TRUE(finished.wait(60000));
  EXPECT_TRUE(finished.first().first().toBool());
  EXPECT_EQ(window.document()->data()->kind, InputKind::sensor_log);
  EXPECT_TRUE(window.windowTitle().contains("log.csv"));
}

}  // namespace
}  // namespace divenav::ui
