// The window opens every format read_dive_file reads through the load job (issue 11): a dive
// log written by the project's own exporter, a file of several dives (the "pick the dive"
// choice), a scooter's route-only file drawn as a track, and a bad file's message with its
// file:line:col.
#include <gtest/gtest.h>

#include <QInputDialog>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <fstream>

#include "export/track_export.hpp"
#include "main_window.hpp"
#include "models/dive_document.hpp"
#include "support/image_checks.hpp"
#include "support/synthetic_dive.hpp"
#include "support/test_paths.hpp"
#include "support/window_fixture.hpp"
#include "views/plan_view.hpp"

namespace divenav::ui {
namespace {

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

double max_of(const std::vector<double>& values) {
  return *std::max_element(values.begin(), values.end());
}

// A scooter console's CSV (Seacraft ENC): 40 rows heading north-east at 5 m, then surfacing.
std::string seacraft_route_csv(int rows) {
  std::string csv = "Date,Time,Pos3Dx,Pos3Dy,Pos3Dz,Course,Pitch,Roll,Distance,Speed,Temp,BattV\n";
  for (int i = 0; i < rows; ++i) {
    char row[160];
    std::snprintf(row, sizeof row, "1.6.2025,10:%02d:%02d,%d,%d,%s,45,0,0,%d,60,20,4.1\n",
                  (2 * i) / 60, (2 * i) % 60, 2 * i, 2 * i, i + 1 < rows ? "5" : "0.2", 3 * i);
    csv += row;
  }
  return csv;
}

TEST(OpenFormats, ADiveLogWrittenByTheUddfExporterOpensAsItsProfile) {
  const auto dir = test::scratch_dir("ui_open_uddf");
  test::SyntheticDiveSettings synthetic;
  synthetic.rate_hz = 1.0;
  const Track source = test::make_synthetic_dive(synthetic);
  TrackExportSettings settings;
  settings.start_utc_s = 1717236000.0;  // 2024-06-01T10:00:00Z
  export_track(dir / "dive.uddf", source, TrackFormat::uddf, settings);

  MainWindow window(nullptr, MainWindow::Layout::fresh);
  ASSERT_TRUE(test::open_and_wait(window, (dir / "dive.uddf").string()));
  const DiveData& data = *window.document()->data();
  EXPECT_EQ(data.kind, InputKind::dive_log);
  EXPECT_EQ(data.input_format, "uddf");
  ASSERT_GT(data.track.size(), 100u);
  // The profile as exported: the same maximum depth and duration (one sample a second).
  EXPECT_NEAR(max_of(data.track.depth_m), max_of(source.depth_m), 0.05);
  EXPECT_NEAR(data.track.t_s.back(), source.t_s.back(), 1.5);
  ASSERT_TRUE(data.track.origin.has_value());  // the site / entry position
  EXPECT_NEAR(data.track.origin->lat_deg, source.origin->lat_deg, 1e-5);
  EXPECT_FALSE(data.notes.empty());  // says that there is no route to draw
}

TEST(OpenFormats, AFileOfSeveralDivesAsksWhichOne) {
  const auto dir = test::scratch_dir("ui_open_several");
  write(dir / "two.ssrf", R"(<divelog program='subsurface' version='3'>
<dives>
<dive number='1' date='2024-05-01' time='09:00:00' duration='10:00 min'>
  <divecomputer model='Shearwater Perdix'>
  <sample time='0:00 min' depth='0.0 m'/><sample time='5:00 min' depth='12.5 m'/>
  <sample time='10:00 min' depth='0.0 m'/>
  </divecomputer>
</dive>
<dive number='2' date='2024-05-01' time='14:00:00' duration='20:00 min'>
  <divecomputer model='Shearwater Perdix'>
  <sample time='0:00 min' depth='0.0 m'/><sample time='10:00 min' depth='21.0 m'/>
  <sample time='20:00 min' depth='0.0 m'/>
  </divecomputer>
</dive>
</dives></divelog>
)");
  MainWindow window(nullptr, MainWindow::Layout::fresh);
  EXPECT_FALSE(test::open_and_wait(window, (dir / "two.ssrf").string()));  // not loaded yet
  QInputDialog* choice = window.dive_choice_dialog();
  ASSERT_NE(choice, nullptr);
  ASSERT_EQ(choice->comboBoxItems().size(), 2);
  EXPECT_TRUE(choice->comboBoxItems()[1].contains("21.0 m"))
      << choice->comboBoxItems()[1].toStdString();
  QSignalSpy finished(&window, &MainWindow::load_finished);
  choice->setTextValue(choice->comboBoxItems()[1]);
  choice->accept();
  ASSERT_TRUE(finished.wait(30000));
  ASSERT_TRUE(finished.first().first().toBool());
  const DiveData& data = *window.document()->data();
  EXPECT_EQ(data.dive_number, 2u);
  EXPECT_DOUBLE_EQ(max_of(data.track.depth_m), 21.0);
  EXPECT_TRUE(window.windowTitle().contains("(dive 2)")) << window.windowTitle().toStdString();
}

TEST(OpenFormats, AScooterRouteOnlyFileIsDrawnAsATrack) {
  const auto dir = test::scratch_dir("ui_open_seacraft");
  write(dir / "scooter.csv", seacraft_route_csv(40));
  MainWindow window(nullptr, MainWindow::Layout::fresh);
  ASSERT_TRUE(test::open_and_wait(window, (dir / "scooter.csv").string()));
  const DiveData& data = *window.document()->data();
  EXPECT_EQ(data.kind, InputKind::dive_log);
  EXPECT_EQ(data.input_format, "seacraft-csv");
  ASSERT_EQ(data.track.size(), 40u);
  // The console's route: 39 steps of 2 m north and 2 m east.
  EXPECT_DOUBLE_EQ(data.track.position_enu_m[39].x(), 78.0);
  EXPECT_DOUBLE_EQ(data.track.position_enu_m[39].y(), 78.0);
  QTest::qWait(200);
  const QImage plan = window.plan_view()->canvas()->grab().toImage();
  plan.save(QString(DIVENAV_TEST_OUTPUT) + "/open_scooter_plan.png");
  EXPECT_GT(test::count_pixels_near(plan, QColor(25, 55, 110), 30), 100);  // the track drawn
}

TEST(OpenFormats, ARealSuuntoDiveRouteIsDrawnAsATrack) {
  DIVENAV_REQUIRE_SHARED(path, "formats/subsurface/suunto_nautic_sidemount.json");
  MainWindow window(nullptr, MainWindow::Layout::fresh);
  ASSERT_TRUE(test::open_and_wait(window, path.string()));
  const DiveData& data = *window.document()->data();
  EXPECT_EQ(data.kind, InputKind::dive_log);
  EXPECT_EQ(data.input_format, "suunto-json");
  ASSERT_GT(data.track.size(), 1000u);  // the watch's DiveRoute, about 1 s apart
  ASSERT_TRUE(data.track.origin.has_value());
  EXPECT_NEAR(data.track.origin->lat_deg, 48.332, 0.01);  // DiveRouteOrigin
  EXPECT_NEAR(max_of(data.track.depth_m), 21.14, 1.0);    // inspect: max depth 21.14 m
  QTest::qWait(200);
  const QImage plan = window.plan_view()->canvas()->grab().toImage();
  plan.save(QString(DIVENAV_TEST_OUTPUT) + "/open_suunto_plan.png");
  EXPECT_GT(test::count_pixels_near(plan, QColor(25, 55, 110), 30), 100);
}

TEST(OpenFormats, ABadFileShowsItsFileLineAndColumn) {
  const auto dir = test::scratch_dir("ui_open_bad");
  const std::string csv = seacraft_route_csv(12);
  write(dir / "cut.csv", csv.substr(0, csv.size() - 20));  // the last row cut short
  MainWindow window(nullptr, MainWindow::Layout::fresh);
  EXPECT_FALSE(test::open_and_wait(window, (dir / "cut.csv").string()));
  const QMessageBox* error = window.error_dialog();
  ASSERT_NE(error, nullptr);
  EXPECT_TRUE(error->text().contains("cut.csv:13:1")) << error->text().toStdString();
  EXPECT_TRUE(window.document()->empty());
}

}  // namespace
}  // namespace divenav::ui
