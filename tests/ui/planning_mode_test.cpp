// The planning mode (issue 13): a divenav-plan opens in the editor, the core planner's slate
// figures appear (steer, kicks, time, ellipses) and the plan view draws the route; an edit is
// evaluated again; File > Save Plan writes what `divenav plan` reads; and over a dive that swam
// the plan in an extra current, each leg's drift is shown.
#include <gtest/gtest.h>

#include <QDockWidget>
#include <QLabel>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <fstream>

#include "main_window.hpp"
#include "models/dive_document.hpp"
#include "plan/plan_outcome.hpp"
#include "support/image_checks.hpp"
#include "support/test_paths.hpp"
#include "support/window_fixture.hpp"
#include "track/track_io.hpp"
#include "views/plan_editor.hpp"
#include "views/plan_view.hpp"
#include "window/plan_document.hpp"

namespace divenav::ui {
namespace {

// The issue's navigation example on each leg: 100 m at 0.40 m/s in 0.10 m/s towards 090°,
// 1.0 m per kick: steer 345.5° on the first leg, 258 s, 103 kicks.
const char* kPlan = R"({"divenav_plan": 1, "water": "salt",
  "model": {"name": "buhlmann", "gf_low": 30, "gf_high": 85}, "descent_m_min": 18,
  "gases": [{"o2": 0.21, "he": 0.0, "cylinder_l": 12, "pressure_bar": 200}],
  "route": {"origin": {"lat": 43.2105, "lon": 5.3372}, "stride_m": 1.0, "swim_mps": 0.4,
            "current": {"mps": 0.1, "towards_deg": 90},
            "uncertainty": {"heading_bias_deg": 3, "heading_leg_deg": 5},
            "legs": [{"course_deg": 0, "distance_m": 100, "depth_m": 9},
                     {"course_deg": 90, "distance_m": 100, "depth_m": 9},
                     {"course_deg": 180, "distance_m": 100, "depth_m": 9}]}}
)";

QString slate_cell(const PlanEditor* editor, int row, int column) {
  const QTableWidgetItem* item = editor->slate_table()->item(row, column);
  return item ? item->text() : QString();
}

bool wait_evaluated(PlanDocument* plan, QSignalSpy& spy) {
  return spy.count() > 0 || spy.wait(20000) || !plan->busy();
}

std::filesystem::path write_plan(const std::filesystem::path& dir) {
  std::ofstream(dir / "plan.json") << kPlan;
  return dir / "plan.json";
}

TEST(PlanningMode, APlanOpensWithItsSlateFiguresAndIsDrawn) {
  const auto dir = test::scratch_dir("ui_planning_open");
  MainWindow window(nullptr, MainWindow::Layout::fresh);
  window.resize(1280, 800);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy evaluated(window.plan_document(), &PlanDocument::evaluated);
  window.open_plan(QString::fromStdString(write_plan(dir).string()));
  ASSERT_TRUE(wait_evaluated(window.plan_document(), evaluated));
  EXPECT_TRUE(window.findChild<QDockWidget*>("planner_dock")->isVisible());
  PlanEditor* editor = window.plan_editor();
  ASSERT_EQ(editor->legs_table()->rowCount(), 3);
  ASSERT_EQ(editor->slate_table()->rowCount(), 3);
  EXPECT_EQ(slate_cell(editor, 0, 3), "346°");  // steer 345.5°
  EXPECT_EQ(slate_cell(editor, 0, 4), "166°");  // its reciprocal
  EXPECT_EQ(slate_cell(editor, 0, 5), "4:18");  // 258.2 s
  EXPECT_EQ(slate_cell(editor, 0, 6), "103");   // kicks
  EXPECT_TRUE(editor->figures_label()->text().contains("no-stop limit"))
      << editor->figures_label()->text().toStdString();
  QTest::qWait(200);
  const QImage plan = window.plan_view()->canvas()->grab().toImage();
  plan.save(QString(DIVENAV_TEST_OUTPUT) + "/planning_plan_view.png");
  EXPECT_GT(test::count_pixels_near(plan, QColor(214, 110, 0), 40), 150);  // the planned legs

  // An edit is evaluated again: the first leg twice as long takes twice the time.
  evaluated.clear();
  editor->legs_table()->item(0, 1)->setData(Qt::EditRole, 200.0);
  ASSERT_TRUE(wait_evaluated(window.plan_document(), evaluated));
  EXPECT_EQ(slate_cell(editor, 0, 5), "8:36");  // 516.4 s
  EXPECT_EQ(slate_cell(editor, 0, 6), "207");
  EXPECT_TRUE(window.plan_document()->modified());

  // Saved, it is a plan `divenav plan` reads, with the edit.
  window.save_plan_to(QString::fromStdString((dir / "saved.json").string()));
  const DivePlan saved = load_dive_plan(dir / "saved.json");
  ASSERT_TRUE(saved.route.has_value());
  EXPECT_DOUBLE_EQ(saved.route->legs[0].distance_m, 200.0);
  EXPECT_DOUBLE_EQ(saved.route->current.towards_deg, 90.0);
  EXPECT_FALSE(window.plan_document()->modified());
  // The slate and the GPX route, written on a worker thread.
  QSignalSpy exported(&window, &MainWindow::plan_exported);
  window.export_plan_to(QString::fromStdString((dir / "slate.pdf").string()));
  ASSERT_TRUE(exported.wait(30000));
  EXPECT_TRUE(exported.first().first().toString().isEmpty())
      << exported.first().first().toString().toStdString();
  EXPECT_GT(std::filesystem::file_size(dir / "slate.pdf"), 1000u);
  EXPECT_FALSE(QImage(QString::fromStdString((dir / "slate.png").string())).isNull());
  std::ifstream gpx(dir / "slate.gpx");
  const std::string route((std::istreambuf_iterator<char>(gpx)), {});
  EXPECT_NE(route.find("<rte>"), std::string::npos);
  std::string output;
  EXPECT_EQ(test::run_divenav("plan " + (dir / "saved.json").string() + " --out " +
                                  (dir / "out").string() + " --no-slate",
                              &output),
            0)
      << output;
}

// A track that swims the plan's legs from 40 s (under at 10 s, then the planned 30 s descent),
// carried 0.05 m/s east beyond the plan's current.
Track swum_track(const PlanOutcome& outcome) {
  Track track;
  const std::size_t rows = 1200;
  track.resize(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = static_cast<double>(i);
    Eigen::Vector2d en = Eigen::Vector2d::Zero();
    double elapsed = t - 40.0;
    for (const LegSolution& leg : outcome.legs) {
      if (elapsed <= 0.0) break;
      en = leg.start_en_m + std::min(elapsed / leg.time_s, 1.0) * (leg.end_en_m - leg.start_en_m);
      elapsed -= leg.time_s;
    }
    en.x() += 0.05 * std::max(0.0, t - 40.0);
    track.t_s[i] = t;
    track.depth_m[i] = t < 10.0 ? 0.0 : 9.0;
    track.position_enu_m[i] = {en.x(), en.y(), -track.depth_m[i]};
    track.device_to_enu[i] = Eigen::Quaterniond::Identity();
    track.cov_en_m2[i] = Eigen::Matrix2d::Identity();
  }
  track.origin = LatLon{43.2105, 5.3372};
  return track;
}

TEST(PlanningMode, ADiveOpenedWithAPlanShowsEachLegsDrift) {
  const auto dir = test::scratch_dir("ui_planning_drift");
  const DivePlan plan = parse_dive_plan(kPlan, "plan.json");
  write_track_csv(dir / "track.csv", swum_track(evaluate_plan(plan, {})));
  MainWindow window(nullptr, MainWindow::Layout::fresh);
  ASSERT_TRUE(test::open_and_wait(window, (dir / "track.csv").string()));
  QSignalSpy evaluated(window.plan_document(), &PlanDocument::evaluated);
  window.open_plan(QString::fromStdString(write_plan(dir).string()));
  ASSERT_TRUE(wait_evaluated(window.plan_document(), evaluated));
  const PlanEvaluation& e = window.plan_document()->evaluation();
  ASSERT_TRUE(e.comparison.has_value());
  ASSERT_EQ(e.comparison->legs.size(), 3u);
  ASSERT_TRUE(e.comparison->extra_current_en_mps.has_value());
  EXPECT_NEAR(e.comparison->extra_current_en_mps->x(), 0.05, 0.005);
  // The last turn point is off by 0.05 m/s over the whole route, east.
  const double route_s =
      e.outcome->legs[0].time_s + e.outcome->legs[1].time_s + e.outcome->legs[2].time_s;
  EXPECT_NEAR(e.comparison->legs[2].end_offset_en_m.x(), 0.05 * route_s, 1.5);
  const QString drift = slate_cell(window.plan_editor(), 2, 9);
  EXPECT_TRUE(drift.startsWith(QString::number(std::lround(0.05 * route_s))))
      << drift.toStdString();
  EXPECT_TRUE(window.plan_editor()->figures_label()->text().contains("beyond the plan"));
  QTest::qWait(200);
  const QImage picture = window.plan_view()->canvas()->grab().toImage();
  picture.save(QString(DIVENAV_TEST_OUTPUT) + "/planning_drift.png");
  EXPECT_GT(test::count_pixels_near(picture, QColor(190, 30, 45), 30), 20);  // the drift lines
}

}  // namespace
}  // namespace divenav::ui
