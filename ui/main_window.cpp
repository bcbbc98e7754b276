#include "main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QInputDialog>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QtConcurrent/QtConcurrentRun>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <utility>

#include "dialogs/import_dialog.hpp"
#include "export/track_export.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "models/demo_cache.hpp"
#include "models/dive_document.hpp"
#include "models/dive_loader.hpp"
#include "models/session_file.hpp"
#include "models/time_cursor.hpp"
#include "render/plan_slate.hpp"
#include "render/view_pictures.hpp"
#include "views/curve_chart_view.hpp"
#include "views/depth_profile_view.hpp"
#include "views/heading_comparison_view.hpp"
#include "views/plan_editor.hpp"
#include "views/plan_view.hpp"
#include "views/signals_view.hpp"
#include "views/summary_panel.hpp"
#include "views/timeline_bar.hpp"
#include "views/track_3d_view.hpp"
#include "vtk/vtk_view_widget.hpp"
#include "window/load_job.hpp"
#include "window/plan_document.hpp"
#include "window/recent_files.hpp"
#include "window/session_autosave.hpp"
#include "window/session_keeper.hpp"
#include "window/step_trace.hpp"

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

}  // namespace

MainWindow::MainWindow(QWidget* parent, Layout layout)
    : QMainWindow(parent),
      document_(new DiveDocument(this)),
      cursor_(new TimeCursor(this)),
      job_(new LoadJob(this)),
      session_(new SessionKeeper(this)),
      plan_document_(new PlanDocument(this)),
      layout_(layout) {
  setObjectName("main_window");
  setAcceptDrops(true);
  resize(1400, 900);
  track_3d_ = new Track3dView(document_, cursor_, this);
  setCentralWidget(track_3d_);
  build_docks();

  timeline_ = new TimelineBar(document_, cursor_, this);
  auto* timeline_bar = new QToolBar(tr("Timeline"), this);
  timeline_bar->setObjectName("timeline_toolbar");
  timeline_bar->setMovable(false);
  timeline_bar->addWidget(timeline_);
  addToolBar(Qt::BottomToolBarArea, timeline_bar);

  progress_label_ = new QLabel(this);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(260);
  cancel_button_ = new QPushButton(tr("Cancel"), this);
  cancel_button_->setObjectName("cancel_loading");
  statusBar()->addPermanentWidget(progress_label_);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_button_);
  for (QWidget* w : std::initializer_list<QWidget*>{progress_label_, progress_, cancel_button_})
    w->hide();
  connect(cancel_button_, &QPushButton::clicked, this, &MainWindow::cancel_loading);

  connect(job_, &LoadJob::progressed, this, &MainWindow::show_progress);
  connect(job_, &LoadJob::finished, this, &MainWindow::on_job_finished);
  autosave_ = new SessionAutosave(
      [this] {
        return AutosaveSnapshot{document_->data(), view_state(), session_extras()};
      },
      this);
  connect(autosave_, &SessionAutosave::failed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(message), 8000);
  });
  // QCoreApplication::exit (e.g. after a screenshot) is a clean exit too.
  connect(qApp, &QCoreApplication::aboutToQuit, autosave_, [this] {
    if (autosave_->active()) autosave_->finish();
  });
  connect(session_, &SessionKeeper::state_changed, this, &MainWindow::update_title);
  // The plan is compared with whatever dive is open, and drawn on the plan view.
  connect(document_, &DiveDocument::changed, this,
          [this] { plan_document_->set_dive(document_->data()); });
  connect(plan_document_, &PlanDocument::evaluated, this, &MainWindow::show_plan_overlay);
  connect(plan_document_, &PlanDocument::changed, this, [this] {
    autosave_->changed();
    update_title();
  });
  connect(track_3d_, &Track3dView::settings_changed, this, &MainWindow::mark_modified);
  connect(plan_, &PlanView::settings_changed, this, &MainWindow::mark_modified);
  build_menus();
  update_title();
  if (layout == Layout::restored) {
    QSettings settings;
    restoreGeometry(settings.value("geometry").toByteArray());
    docks_sized_ = restoreState(settings.value("window_state").toByteArray());
  }
  statusBar()->showMessage(tr("Open a log, a track or a session (File menu, or drop it here)."));
}

MainWindow::~MainWindow() = default;

void MainWindow::build_docks() {
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  const auto dock = [this](QWidget* widget, const QString& title, const char* name,
                           Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(widget);
    addDockWidget(area, d);
    return d;
  };
  plan_ = new PlanView(document_, cursor_, this);
  summary_ = new SummaryPanel(document_, this);
  depth_ = new DepthProfileView(document_, cursor_, this);
  heading_ = new HeadingComparisonView(document_, cursor_, this);
  signals_ = new SignalsView(document_, cursor_, this);
  QDockWidget* plan =
      dock(plan_, tr("Plan view (north up, 95% ellipses)"), "plan_dock", Qt::RightDockWidgetArea);
  QDockWidget* summary = dock(summary_, tr("Summary"), "summary_dock", Qt::RightDockWidgetArea);
  QDockWidget* depth = dock(depth_, tr("Depth profile"), "depth_dock", Qt::BottomDockWidgetArea);
  QDockWidget* heading =
      dock(heading_, tr("Kalman comparison (heading)"), "heading_dock", Qt::BottomDockWidgetArea);
  QDockWidget* signal = dock(signals_, tr("Signals"), "signals_dock", Qt::BottomDockWidgetArea);
  plan_editor_ = new PlanEditor(plan_document_, this);
  QDockWidget* planner =
      dock(plan_editor_, tr("Planner (divenav-plan)"), "planner_dock", Qt::LeftDockWidgetArea);
  planner->hide();
  splitDockWidget(plan, summary, Qt::Vertical);
  tabifyDockWidget(depth, heading);
  tabifyDockWidget(heading, signal);
  depth->raise();
}

void MainWindow::size_docks() {
  // In proportion to the window (applied once it has its size): the 3-D view keeps the largest
  // share, the charts below get a third of the height, plan and summary share the right column.
  auto* plan = findChild<QDockWidget*>("plan_dock");
  auto* summary = findChild<QDockWidget*>("summary_dock");
  auto* depth = findChild<QDockWidget*>("depth_dock");
  resizeDocks({plan}, {static_cast<int>(0.36 * width())}, Qt::Horizontal);
  resizeDocks({depth}, {static_cast<int>(0.32 * height())}, Qt::Vertical);
  const int column = static_cast<int>(0.62 * height());
  resizeDocks({plan, summary}, {column * 3 / 5, column * 2 / 5}, Qt::Vertical);
  size_planner();
}

void MainWindow::size_planner() {
  // The editor and its slate need room: the 3-D view and the charts below give it.
  auto* planner = findChild<QDockWidget*>("planner_dock");
  if (!planner->isVisible()) return;
  resizeDocks({planner}, {static_cast<int>(0.45 * width())}, Qt::Horizontal);
  resizeDocks({findChild<QDockWidget*>("depth_dock")}, {static_cast<int>(0.22 * height())},
              Qt::Vertical);
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (!docks_sized_) {
    docks_sized_ = true;
    // Once the shown window has laid its docks out (resizeDocks before that is not kept).
    QTimer::singleShot(0, this, &MainWindow::size_docks);
  }
}

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  const auto add = [this](QMenu* menu, const QString& text, const QKeySequence& keys, auto slot) {
    QAction* action = menu->addAction(text);
    action->setShortcut(keys);
    connect(action, &QAction::triggered, this, slot);
    return action;
  };
  add(file, tr("&Open…"), QKeySequence::Open, &MainWindow::choose_and_open);
  add(file, tr("Open &folder (phone recording)…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O),
      &MainWindow::choose_and_open_folder);
  add(file, tr("&Import log…"), QKeySequence(Qt::CTRL | Qt::Key_I), &MainWindow::choose_and_import);
  add(file, tr("Open &demo dive"), QKeySequence(Qt::CTRL | Qt::Key_D), &MainWindow::open_demo);
  recent_ = new RecentFiles(file->addMenu(tr("Open &recent")), this);
  connect(recent_, &RecentFiles::open_requested, this,
          [this](const QString& path) { open_path(path); });
  file->addSeparator();
  add(file, tr("&Save session"), QKeySequence::Save, &MainWindow::save_session);
  add(file, tr("Save session &as…"), QKeySequence::SaveAs, &MainWindow::save_session_as);
  file->addSeparator();
  add(file, tr("&New plan"), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_N), &MainWindow::new_plan);
  add(file, tr("Open p&lan…"), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_O),
      &MainWindow::choose_and_open_plan);
  add(file, tr("Save pla&n"), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_S), &MainWindow::save_plan);
  add(file, tr("Save plan as…"), QKeySequence(), &MainWindow::save_plan_as);
  add(file, tr("Export plan slate and route…"), QKeySequence(),
      &MainWindow::choose_and_export_plan);
  file->addSeparator();
  add(file, tr("&Export track…"), QKeySequence(Qt::CTRL | Qt::Key_E),
      &MainWindow::choose_and_export_track);
  add(file, tr("Export &pictures…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E),
      &MainWindow::choose_and_export_pictures);
  file->addSeparator();
  add(file, tr("&Cancel loading"), QKeySequence(Qt::Key_Escape), &MainWindow::cancel_loading);
  add(file, tr("&Quit"), QKeySequence::Quit, &QWidget::close);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  add(view, tr("&Play / pause"), QKeySequence(Qt::Key_Space),
      [this] { timeline_->toggle_playing(); });
  add(view, tr("Step &back 5 s"), QKeySequence(Qt::CTRL | Qt::Key_Left),
      [this] { timeline_->step(-5.0); });
  add(view, tr("Step &forward 5 s"), QKeySequence(Qt::CTRL | Qt::Key_Right),
      [this] { timeline_->step(5.0); });
  add(view, tr("Step back 1 min"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Left),
      [this] { timeline_->step(-60.0); });
  add(view, tr("Step forward 1 min"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Right),
      [this] { timeline_->step(60.0); });
  add(view, tr("Go to &start"), QKeySequence(Qt::CTRL | Qt::Key_Home),
      [this] { cursor_->set_time_s(cursor_->start_s()); });
  add(view, tr("Go to &end"), QKeySequence(Qt::CTRL | Qt::Key_End),
      [this] { cursor_->set_time_s(cursor_->end_s()); });
  add(view, tr("&Reset 3-D view"), QKeySequence(Qt::CTRL | Qt::Key_R),
      [this] { track_3d_->reset_view(); });
  QAction* planning = add(view, tr("P&lanning mode"), QKeySequence(Qt::CTRL | Qt::Key_P), [this] {
    set_planning_mode(!findChild<QDockWidget*>("planner_dock")->isVisible());
  });
  planning->setObjectName("planning_mode_action");
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  add(help, tr("&Keyboard and mouse"), QKeySequence::HelpContents, &MainWindow::show_shortcuts);
  add(help, tr("&About DiveNav"), QKeySequence(), [this] {
    QMessageBox::about(
        this, tr("About DiveNav"),
        tr("DiveNav %1 reconstructs a diver's 3-D track from an inertial log.\n"
           "Based on the ESGI 85 study “Inertial Navigation for Divers” (Mac Manus & Brown).")
            .arg(QCoreApplication::applicationVersion()));
  });
}

void MainWindow::show_shortcuts() {
  QMessageBox::information(
      this, tr("Keyboard and mouse"),
      tr("Everywhere: Space play/pause · Ctrl+←/→ 5 s · Ctrl+Shift+←/→ 1 min · Ctrl+Home/End "
         "start/end\n"
         "3-D view: drag rotate · wheel zoom · Shift+drag pan · Ctrl+drag spin · click on the "
         "track moves the cursor · R or Ctrl+R reset\n"
         "Plan view: wheel zoom · drag pan · click moves the cursor · double click fits\n"
         "Charts: click or drag moves the cursor · wheel zooms time · double click shows the whole "
         "dive\n"
         "Files: Ctrl+O open · Ctrl+I import a log · Ctrl+D demo · Ctrl+S save session · Ctrl+E "
         "export track · Esc cancel loading"));
}

void MainWindow::open_path(const QString& path, const ProcessSettings& settings,
                           std::size_t dive_number) {
  const std::filesystem::path file = to_path(path);
  load_settings_ = settings;
  show_loading(tr("Opening %1").arg(QFileInfo(path).fileName()));
  job_->start(path, [file, settings, dive_number](const std::atomic<bool>& cancel,
                                                  const LoadJob::Progress& progress) {
    return load_input(file, settings, progress, &cancel, dive_number);
  });
}

void MainWindow::open_demo() {
  show_loading(tr("Preparing the demo dive"));
  job_->start(QString(), [](const std::atomic<bool>& cancel, const LoadJob::Progress& progress) {
    return cached_demo_dive({}, progress, &cancel);
  });
}

bool MainWindow::busy() const {
  return job_->busy();
}

void MainWindow::cancel_loading() {
  job_->cancel();
}

void MainWindow::show_loading(const QString& what) {
  progress_label_->setText(what);
  progress_->setValue(0);
  for (QWidget* w : std::initializer_list<QWidget*>{progress_label_, progress_, cancel_button_})
    w->show();
}

void MainWindow::show_progress(double fraction, const QString& stage) {
  progress_->setValue(static_cast<int>(fraction * 1000.0));
  progress_->setFormat(stage + "  %p%");
}

void MainWindow::on_job_finished(const LoadOutcome& outcome) {
  const StepTrace step("the window takes the loaded dive");
  for (QWidget* w : std::initializer_list<QWidget*>{progress_label_, progress_, cancel_button_})
    w->hide();
  const bool restored = std::exchange(restoring_, false);
  const QString& path = job_->path();
  const QString name = path.isEmpty() ? tr("the demo dive") : QFileInfo(path).fileName();
  if (outcome.cancelled) {
    statusBar()->showMessage(
        tr("Loading %1 cancelled; the dive shown before is still open.").arg(name), 8000);
    emit load_finished(false);
    return;
  }
  if (!outcome.dive_choices.isEmpty()) {
    ask_which_dive(path, outcome.dive_choices);
    emit load_finished(false);
    return;
  }
  if (!outcome.error.isEmpty() || !outcome.data) {
    show_error(tr("Could not open %1").arg(name), outcome.error);
    emit load_finished(false);
    return;
  }
  if (!path.isEmpty() && layout_ == Layout::restored && !restored) recent_->remember(path);
  const bool is_session = outcome.data->kind == InputKind::session;
  apply_loaded(outcome.data, outcome.views);
  // Applying a session's saved view is not a change to it; a restored autosave is unsaved work.
  session_->opened(is_session && !restored ? path : QString());
  if (restored) session_->mark_modified();
  if (!outcome.data->plan_json.empty()) {
    plan_document_->restore_text(outcome.data->plan_json);
    set_planning_mode(true);
  }
  autosave_->input_changed();
  emit load_finished(true);
}

void MainWindow::apply_loaded(std::shared_ptr<DiveData> data,
                              std::shared_ptr<const PreparedViews> views) {
  const Track& track = data->track;
  const std::optional<ViewState> saved = data->saved_view;
  cursor_->set_range(track.size() ? track.t_s.front() : 0.0, track.size() ? track.t_s.back() : 0.0);
  document_->set_data(std::move(data), std::move(views));
  if (saved) apply_view_state(*saved);
  statusBar()->showMessage(
      tr("%1 samples, %2 min")
          .arg(track.size())
          .arg(track.size() ? (track.t_s.back() - track.t_s.front()) / 60.0 : 0.0, 0, 'f', 1),
      8000);
}

void MainWindow::show_error(const QString& title, const QString& message) {
  if (error_dialog_) error_dialog_->close();
  auto* box = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, this);
  box->setObjectName("error_dialog");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setTextInteractionFlags(Qt::TextSelectableByMouse);
  box->setInformativeText(
      document_->empty() ? tr("Nothing was changed on disk.")
                         : tr("Nothing was changed on disk; the dive shown before stays open."));
  error_dialog_ = box;
  box->open();
  statusBar()->showMessage(title, 8000);
}

void MainWindow::ask_which_dive(const QString& path, const QStringList& choices) {
  if (dive_dialog_) dive_dialog_->close();
  auto* dialog = new QInputDialog(this);
  dialog->setObjectName("dive_choice_dialog");
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(tr("Pick the dive"));
  dialog->setLabelText(tr("%1 holds %2 dives. Which one should be opened?")
                           .arg(QFileInfo(path).fileName())
                           .arg(choices.size()));
  dialog->setComboBoxItems(choices);
  dialog->setComboBoxEditable(false);
  dialog->setOption(QInputDialog::UseListViewForComboBoxItems);
  connect(dialog, &QInputDialog::textValueSelected, this,
          [this, path, choices](const QString& text) {
            const auto index = choices.indexOf(text);
            if (index >= 0) open_path(path, load_settings_, static_cast<std::size_t>(index) + 1);
          });
  dive_dialog_ = dialog;
  dialog->open();
  statusBar()->showMessage(tr("%1 holds several dives: pick one").arg(QFileInfo(path).fileName()),
                           8000);
}

QInputDialog* MainWindow::dive_choice_dialog() const {
  return dive_dialog_.data();
}

std::vector<QWidget*> MainWindow::view_widgets() const {
  // The summary draws in the widget its scroll area shows.
  std::vector<QWidget*> out{track_3d_->vtk_widget(), plan_->canvas(),
                            summary_->findChild<QWidget*>("summary_content")};
  for (QAbstractScrollArea* chart : std::initializer_list<QAbstractScrollArea*>{
           depth_, heading_->heading_chart(), heading_->residual_chart(), signals_->axes_chart(),
           signals_->filtered_chart(), signals_->magnitude_chart()}) {
    out.push_back(chart->viewport());  // a chart paints in its viewport
  }
  return out;
}

QMessageBox* MainWindow::error_dialog() const {
  return error_dialog_.data();
}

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
  try {
    save_session_to(session_->path());
  } catch (const std::exception& error) {
    show_error(tr("Could not save the session"), QString::fromStdString(error.what()));
  }
}

void MainWindow::save_session_as() {
  if (document_->empty()) return;
  QString path = QFileDialog::getSaveFileName(this, tr("Save session"), last_directory(),
                                              tr("DiveNav sessions (*.divenav)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += ".divenav";
  remember_directory(path);
  try {
    save_session_to(path);
  } catch (const std::exception& error) {
    show_error(tr("Could not save the session"), QString::fromStdString(error.what()));
  }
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
  try {
    export_track_to(path);
  } catch (const std::exception& error) {
    show_error(tr("Could not export the track"), QString::fromStdString(error.what()));
  }
}

void MainWindow::choose_and_export_pictures() {
  if (document_->empty()) return;
  const QString directory =
      QFileDialog::getExistingDirectory(this, tr("Folder for the pictures"), last_directory());
  if (directory.isEmpty()) return;
  try {
    export_pictures_to(directory);
  } catch (const std::exception& error) {
    show_error(tr("Could not export the pictures"), QString::fromStdString(error.what()));
  }
}

void MainWindow::mark_modified() {
  if (!document_->empty()) session_->mark_modified();
  autosave_->changed();
}

void MainWindow::set_planning_mode(bool on) {
  auto* planner = findChild<QDockWidget*>("planner_dock");
  const bool was_visible = planner->isVisible();
  planner->setVisible(on);
  // A mode: the 3-D view gives its room to the editor and the plan view, and comes back after.
  track_3d_->setVisible(!on);
  if (!on) return;
  findChild<QDockWidget*>("plan_dock")->raise();
  // Once the dock is laid out (and after the first show's own sizing).
  if (!was_visible) QTimer::singleShot(0, this, &MainWindow::size_planner);
  if (!plan_document_->has_plan() && !plan_document_->busy()) new_plan();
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
  try {
    save_plan_to(plan_document_->path());
  } catch (const std::exception& error) {
    show_error(tr("Could not save the plan"), QString::fromStdString(error.what()));
  }
}

void MainWindow::save_plan_as() {
  if (!plan_document_->has_plan()) return;
  QString path = QFileDialog::getSaveFileName(this, tr("Save plan"), last_directory(),
                                              tr("DiveNav plans (*.json)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += ".json";
  remember_directory(path);
  try {
    save_plan_to(path);
  } catch (const std::exception& error) {
    show_error(tr("Could not save the plan"), QString::fromStdString(error.what()));
  }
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
  QString path = QFileDialog::getSaveFileName(this, tr("Export the plan's slate"), last_directory(),
                                              tr("Slate PDF (*.pdf)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += ".pdf";
  remember_directory(path);
  export_plan_to(path);
}

void MainWindow::show_plan_overlay() {
  const Track* track = document_->empty() ? nullptr : &document_->track();
  const auto overlay = plan_overlay(plan_document_->evaluation(), track);
  plan_->canvas()->set_plan_overlay(overlay ? std::make_shared<const PlanOverlay>(*overlay)
                                            : nullptr);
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

bool MainWindow::offer_restore(RestoreAnswer answer) {
  const std::optional<QDateTime> written = autosave_->left_over();
  if (!written) return false;
  const QString when = written->toString("HH:mm");
  bool accept = answer == RestoreAnswer::accept;
  if (answer == RestoreAnswer::ask) {
    accept = QMessageBox::question(
                 this, tr("Restore the session?"),
                 tr("DiveNav did not close cleanly; restore the session from %1?").arg(when),
                 QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
  }
  if (!accept) {
    autosave_->set_aside_left_over();
    return false;
  }
  std::printf("restoring the session autosaved at %s (%s)\n", when.toLocal8Bit().constData(),
              autosave_->file_path().toLocal8Bit().constData());
  std::fflush(stdout);
  // Read into memory by the load job before the next autosave replaces the file.
  restoring_ = true;
  open_path(autosave_->file_path());
  return true;
}

void MainWindow::update_title() {
  const auto& data = *document_->data();
  setWindowTitle(data.title.empty()
                     ? tr("DiveNav")
                     : tr("%1[*] — DiveNav").arg(QString::fromStdString(data.title)));
  setWindowModified(session_->modified());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!session_->confirm_close(this, [this] { save_session(); })) {
    event->ignore();
    return;
  }
  if (layout_ == Layout::restored) {
    QSettings settings;
    settings.setValue("geometry", saveGeometry());
    settings.setValue("window_state", saveState());
  }
  if (autosave_->active()) autosave_->finish();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  event->acceptProposedAction();
  open_path(urls.first().toLocalFile());
}

}  // namespace divenav::ui
