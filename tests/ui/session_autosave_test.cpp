// The window never loses work (issue 14): the real window process autosaves the session of the
// file it opened, is killed with SIGKILL, and the next start offers that session back (accepted
// here with --restore accept, the non-interactive answer), restores the same dive, and removes
// the autosave on its clean exit.
#include <gtest/gtest.h>

#include <signal.h>

#include <QDateTime>
#include <QFileInfo>
#include <QProcess>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <fstream>
#include <nlohmann/json.hpp>

#include "main_window.hpp"
#include "support/test_paths.hpp"
#include "views/plan_editor.hpp"
#include "window/plan_document.hpp"

namespace divenav {
namespace {

// A scooter console's route (Seacraft CSV): opens in well under a second.
void write_route(const std::filesystem::path& path) {
  std::ofstream out(path);
  out << "Date,Time,Pos3Dx,Pos3Dy,Pos3Dz,Course,Pitch,Roll,Distance,Speed,Temp,BattV\n";
  for (int i = 0; i < 30; ++i) {
    out << "1.6.2025,10:" << (i < 30 ? "00" : "01") << ":" << (i < 5 ? "0" : "") << 2 * i << ","
        << i << "," << 2 * i << ",4,30,0,0," << 3 * i << ",60,20,4.1\n";
  }
}

TEST(SessionAutosave, AKilledWindowsSessionIsOfferedBackAtTheNextStart) {
  const auto dir = test::scratch_dir("ui_autosave_kill");
  const auto state = dir / "state";
  const auto route = dir / "scooter.csv";
  write_route(route);
  const QString autosave = QString::fromStdString((state / "autosave.divenav").string());

  // The user's settings and state stay out of it: both point into the test's folder.
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert("DIVENAV_STATE_DIR", QString::fromStdString(state.string()));
  environment.insert("XDG_CONFIG_HOME", QString::fromStdString((dir / "config").string()));
  QProcess first;
  first.setProcessEnvironment(environment);
  first.setProcessChannelMode(QProcess::MergedChannels);
  first.start(DIVENAV_EXECUTABLE, {QString::fromStdString(route.string())});
  ASSERT_TRUE(first.waitForStarted(10000));
  // Opening the file is a change of input: autosaved at once, not after the interval.
  for (int waited_ms = 0; !QFileInfo::exists(autosave) && waited_ms < 60000; waited_ms += 100)
    QTest::qWait(100);
  ASSERT_TRUE(QFileInfo::exists(autosave)) << first.readAll().toStdString();
  ::kill(static_cast<pid_t>(first.processId()), SIGKILL);
  ASSERT_TRUE(first.waitForFinished(10000));
  EXPECT_EQ(first.exitStatus(), QProcess::CrashExit);

  // What the killed window left: a whole session of the scooter file.
  std::ifstream in(autosave.toStdString());
  const nlohmann::json session = nlohmann::json::parse(in);
  EXPECT_EQ(session.at("divenav_session").get<int>(), 1);
  EXPECT_EQ(session.at("input").at("kind").get<std::string>(), "divelog");
  EXPECT_EQ(session.at("input").at("path").get<std::string>(),
            std::filesystem::absolute(route).string());
  EXPECT_TRUE(session.contains("autosaved_utc"));
  const QString when = QFileInfo(autosave).lastModified().toString("HH:mm");

  // The next start offers it back; accepted, the same dive is shown again.
  const auto png = dir / "restored.png";
  const std::string env = "env DIVENAV_STATE_DIR='" + state.string() + "' XDG_CONFIG_HOME='" +
                          (dir / "config").string() + "'";
  std::string output;
  ASSERT_EQ(test::run_divenav("--restore accept --screenshot " + png.string(), &output, env), 0)
      << output;
  EXPECT_NE(output.find("restoring the session autosaved at " + when.toStdString()),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("scooter.csv"), std::string::npos) << output;  // the window's title
  EXPECT_TRUE(std::filesystem::exists(png));
  // A clean exit leaves no autosave behind, so the start after it offers nothing.
  EXPECT_FALSE(QFileInfo::exists(autosave));
  ASSERT_EQ(test::run_divenav(route.string() + " --restore accept --screenshot " + png.string(),
                              &output, env),
            0)
      << output;
  EXPECT_EQ(output.find("restoring"), std::string::npos) << output;
}

std::string text_of(const QString& path) {
  std::ifstream in(path.toStdString());
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// In the window's own process: the plan being edited (nothing else open) goes into the autosave,
// and a window started after one that did not exit cleanly gets it back in its editor.
TEST(SessionAutosave, ThePlanBeingEditedIsKeptAndOfferedBack) {
  const auto dir = test::scratch_dir("ui_autosave_plan");
  qputenv("DIVENAV_STATE_DIR", QByteArray::fromStdString(dir.string()));
  qputenv("DIVENAV_AUTOSAVE_S", "0.2");
  const QString autosave = QString::fromStdString((dir / "autosave.divenav").string());
  {
    ui::MainWindow window(nullptr, ui::MainWindow::Layout::fresh);
    window.show();
    window.start_autosave();
    window.new_plan();
    window.plan_editor()->legs_table()->item(0, 1)->setData(Qt::EditRole, 150.0);
    for (int waited_ms = 0; text_of(autosave).find("150") == std::string::npos && waited_ms < 20000;
         waited_ms += 100) {
      QTest::qWait(100);
    }
    const nlohmann::json session = nlohmann::json::parse(text_of(autosave));
    ASSERT_TRUE(session.contains("plan")) << session.dump();
    EXPECT_DOUBLE_EQ(session["plan"]["route"]["legs"][0]["distance_m"].get<double>(), 150.0);
  }  // gone without a clean exit (no close, no quit): the autosave stays
  ASSERT_TRUE(QFileInfo::exists(autosave));
  {
    ui::MainWindow window(nullptr, ui::MainWindow::Layout::fresh);
    window.show();
    window.start_autosave();
    QSignalSpy evaluated(window.plan_document(), &ui::PlanDocument::evaluated);
    ASSERT_TRUE(window.offer_restore(ui::MainWindow::RestoreAnswer::accept));
    ASSERT_TRUE(evaluated.wait(30000));
    const QTableWidget* legs = window.plan_editor()->legs_table();
    ASSERT_EQ(legs->rowCount(), 4);
    EXPECT_DOUBLE_EQ(legs->item(0, 1)->data(Qt::EditRole).toDouble(), 150.0);
    EXPECT_TRUE(window.plan_document()->modified());  // restored work is not saved anywhere yet
    window.close();                                   // a clean exit removes the autosave
  }
  EXPECT_FALSE(QFileInfo::exists(autosave));
  qunsetenv("DIVENAV_STATE_DIR");
  qunsetenv("DIVENAV_AUTOSAVE_S");
}

}  // namespace
}  // namespace divenav
