// MainWindow, the file commands: the dialogs that open, import, save and export (sessions, tracks,
// pictures, plans) and what a session keeps of the window (view state, plan).
// The composition root is main_window.cpp; opening a dive main_window_loading.cpp.
#include "main_window.hpp"

#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMessageBox>
#include <QStatusBar>
#include <QtConcurrent/QtConcurrentRun>
#include <nlohmann/json.hpp>
#include <utility>

#include "dialogs/import_dialog.hpp"
#include "export/track_export.hpp"
#include "io/file_text.hpp"
#include "models/dive_document.hpp"
#include "models/dive_loader.hpp"
#include "models/session_file.hpp"
#include "models/time_cursor.hpp"
#include "render/plan_slate.hpp"
#include "render/view_pictures.hpp"
#include "views/plan_editor.hpp"
#include "views/plan_view.hpp"
#include "views/track_3d_view.hpp"
#include "vtk/vtk_view_widget.hpp"
#include "window/plan_document.hpp"
#include "window/recent_files.hpp"
#include "window/session_autosave.hpp"
#include "window/session_keeper.hpp"

namespace divenav::ui {

namespace {

// Formats are found from the content (docs/formats.md); the filter only helps to find files.
const QString kOpenFilter = QObject::tr(
    "Dive files (*.csv *.csv.gz *.gz *.divenav *.json *.fit *.xml *.ssrf *.uddf *.zip);;"
    "Sensor logs and phone recordings (*.csv *.csv.gz *.gz *.zip);;"
    "Dive computers (*.json *.fit *.xml *.ssrf *.uddf);;Scooter consoles (*.csv);;"
    "DiveNav sessions (*.divenav *.json);;All files (*)");

std::filesystem::path to_path(const QString& path) {
  return std::filesystem::path(path.toStdString());
}

QString last_directory() {
  return RecentFiles::last_directory();
}

void remember_directory(const QString& file) {
  RecentFiles::remember_directory(file);
}

// A file to save to, asked in a dialog; `suffix` added when the name has none. Empty when
// cancelled.
QString ask_save_path(QWidget* parent, const QString& title, const QString& filter,
                      const QString& suffix) {
  QString path = QFileDialog::getSaveFileName(parent, title, last_directory(), filter);
  if (path.isEmpty()) return path;
  if (QFileInfo(path).suffix().isEmpty()) path += suffix;
  remember_directory(path);
  return path;
}

}  // namespace

ViewState MainWindow::view_state() const {
  ViewState state;
  state.colouring = colouring_name(track_3d_->colouring());
  state.depth_exaggeration = track_3d_->depth_exaggeration();
  state.ellipse_spacing_s = plan_->canvas()->style().ellipse_spacing_s;
  state.plan_grid = plan_->canvas()->style().lat_lon_grid ? "latlon" : "metres";
  if (!document_->empty()) state.cursor_t_s = cursor_->time_s();
  return state;
}

void MainWindow::apply_view_state(const ViewState& state) {
  if (const auto colouring = colouring_from_name(state.colouring))
    track_3d_->set_colouring(*colouring);
  if (state.depth_exaggeration) track_3d_->set_depth_exaggeration(*state.depth_exaggeration);
  plan_->set_ellipse_spacing_s(state.ellipse_spacing_s);
  plan_->set_lat_lon_grid(state.plan_grid == "latlon");
  if (state.cursor_t_s) cursor_->set_time_s(*state.cursor_t_s);
}

void MainWindow::save_session_to(const QString& path) {
  session_->save_to(path, *document_->data(), view_state(), session_extras());
  recent_->remember(path);
  statusBar()->showMessage(tr("Session saved to %1").arg(path), 8000);
}

void MainWindow::export_track_to(const QString& path) {
  const auto format = track_format_from_path(to_path(path));
  if (!format) throw std::runtime_error("give the file a .csv, .geojson, .gpx or .kml extension");
  TrackExportSettings settings;
  settings.every_s = *format == TrackFormat::csv ? 0.0 : 1.0;
  settings.name = document_->data()->title;
  export_track(to_path(path), document_->track(), *format, settings);
  statusBar()->showMessage(tr("Track exported to %1").arg(path), 8000);
}

void MainWindow::export_pictures_to(const QString& directory) {
  const auto data = document_->data();
  const ViewState state = view_state();
  const QSize size(1280, 800);
  for (const ViewId view : all_views()) {
    const QImage image =
        view == ViewId::track3d
            ? track_3d_->vtk_widget()->grabFramebuffer()
            : render_2d_view(view, data, state, cursor_->time_s(), size, document_->views());
    const QString path = QDir(directory).filePath(QString::fromStdString(view_name(view)) + ".png");
    if (!image.save(path, "PNG")) throw std::runtime_error("could not write " + path.toStdString());
  }
  statusBar()->showMessage(tr("Pictures of every view written to %1").arg(directory), 8000);
}

void MainWindow::run_or_show_error(const QString& title, const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& error) {
    show_error(title, QString::fromStdString(error.what()));
  }
}

void MainWindow::choose_and_open() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a log, track or session"),
                                                    last_directory(), kOpenFilter);
  if (path.isEmpty()) return;
  remember_directory(path);
  open_path(path);
}

void MainWindow::choose_and_open_folder() {
  const QString path = QFileDialog::getExistingDirectory(
      this, tr("Open a phone recording (Sensor Logger or phyphox folder)"), last_directory());
  if (path.isEmpty()) return;
  remember_directory(path);
  open_path(path);
}

void MainWindow::choose_and_import() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Import a sensor log"), last_directory(),
                                   tr("Sensor logs (*.csv *.csv.gz *.gz);;All files (*)"));
  if (path.isEmpty()) return;
  remember_directory(path);
  ImportDialog dialog(this);
  if (dialog.exec() != QDialog::Accepted) return;
  open_path(path, dialog.settings());
}

void MainWindow::save_session() {
  if (session_->path().isEmpty()) {
    save_session_as();
    return;
  }
  run_or_show_error(tr("Could not save the session"), [&] { save_session_to(session_->path()); });
}

void MainWindow::save_session_as() {
  if (document_->empty()) return;
  const QString path =
      ask_save_path(this, tr("Save session"), tr("DiveNav sessions (*.divenav)"), ".divenav");
  if (path.isEmpty()) return;
  run_or_show_error(tr("Could not save the session"), [&] { save_session_to(path); });
}

void MainWindow::choose_and_export_track() {
  if (document_->empty()) return;
  QString filter;
  QString path = QFileDialog::getSaveFileName(
      this, tr("Export track"), last_directory(),
      tr("GPX (*.gpx);;KML (*.kml);;GeoJSON (*.geojson);;DiveNav track CSV (*.csv)"), &filter);
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += "." + filter.section("*.", 1).section(')', 0, 0);
  remember_directory(path);
  run_or_show_error(tr("Could not export the track"), [&] { export_track_to(path); });
}

void MainWindow::choose_and_export_pictures() {
  if (document_->empty()) return;
  const QString directory =
      QFileDialog::getExistingDirectory(this, tr("Folder for the pictures"), last_directory());
  if (directory.isEmpty()) return;
  run_or_show_error(tr("Could not export the pictures"), [&] { export_pictures_to(directory); });
}

void MainWindow::new_plan() {
  plan_editor_->show_plan(PlanEditor::starter_plan());
  plan_document_->set_plan(PlanEditor::starter_plan());
  set_planning_mode(true);
}

void MainWindow::open_plan(const QString& path) {
  plan_document_->open(path);
  set_planning_mode(true);
}

void MainWindow::save_plan_to(const QString& path) {
  plan_document_->save_to(path);
  statusBar()->showMessage(tr("Plan saved to %1").arg(path), 8000);
}

void MainWindow::choose_and_open_plan() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a dive plan"), last_directory(),
                                                    tr("DiveNav plans (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  remember_directory(path);
  open_plan(path);
}

void MainWindow::save_plan() {
  if (plan_document_->path().isEmpty()) {
    save_plan_as();
    return;
  }
  run_or_show_error(tr("Could not save the plan"), [&] { save_plan_to(plan_document_->path()); });
}

void MainWindow::save_plan_as() {
  if (!plan_document_->has_plan()) return;
  const QString path = ask_save_path(this, tr("Save plan"), tr("DiveNav plans (*.json)"), ".json");
  if (path.isEmpty()) return;
  run_or_show_error(tr("Could not save the plan"), [&] { save_plan_to(path); });
}

void MainWindow::export_plan_to(const QString& slate_pdf) {
  const PlanEvaluation& e = plan_document_->evaluation();
  if (!e.plan || !e.outcome) {
    emit plan_exported(tr("the plan has not been evaluated (or the planner refused it)"));
    return;
  }
  const std::filesystem::path pdf = to_path(slate_pdf);
  auto* watcher = new QFutureWatcher<QString>(this);
  connect(watcher, &QFutureWatcher<QString>::finished, this, [this, watcher, slate_pdf] {
    const QString error = watcher->result();
    watcher->deleteLater();
    if (error.isEmpty()) {
      statusBar()->showMessage(tr("Slate and route written beside %1").arg(slate_pdf), 8000);
    } else {
      show_error(tr("Could not export the plan"), error);
    }
    emit plan_exported(error);
  });
  watcher->setFuture(QtConcurrent::run([plan = e.plan, outcome = e.outcome, pdf]() -> QString {
    try {
      std::filesystem::path png = pdf;
      write_plan_slate(pdf, png.replace_extension(".png"), *plan, *outcome);
      if (const auto gpx = route_gpx(*plan, *outcome)) {
        std::filesystem::path route = pdf;
        write_file_text(route.replace_extension(".gpx"), *gpx);
      }
    } catch (const std::exception& error) {
      return QString::fromStdString(error.what());
    }
    return QString();
  }));
}

void MainWindow::choose_and_export_plan() {
  if (!plan_document_->has_plan()) return;
  const QString path =
      ask_save_path(this, tr("Export the plan's slate"), tr("Slate PDF (*.pdf)"), ".pdf");
  if (path.isEmpty()) return;
  export_plan_to(path);
}

SessionExtras MainWindow::session_extras() const {
  SessionExtras extras;
  // Only a plan that is JSON: an unreadable file opened as a plan is not kept in sessions.
  if (plan_document_->has_plan() && nlohmann::json::accept(plan_document_->text()))
    extras.plan_json = plan_document_->text();
  return extras;
}

void MainWindow::start_autosave() {
  autosave_->start();
}

}  // namespace divenav::ui
