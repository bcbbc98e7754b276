// The main window's composition root: the views and their docks, menus, the planning mode,
// the title, closing and drops. Opening a dive is in main_window_loading.cpp, the file commands
// (sessions, exports, plans) in main_window_files.cpp.
#include "main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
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
#include <algorithm>
#include <utility>

#include "models/dive_document.hpp"
#include "models/time_cursor.hpp"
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
  {
    const StepTrace step("3-D view constructed");
    track_3d_ = new Track3dView(document_, cursor_, this);
  }
  setCentralWidget(track_3d_);
  {
    const StepTrace step("docks built (plan, summary, charts, planner)");
    build_docks();
  }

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
  // The charts keep the height at which their labels stay legible (a 210-pixel chart,
  // tests/ui/chart_legibility_test.cpp; the dock adds its title and tabs).
  constexpr int kLegibleChartDock_px = 260;
  resizeDocks({findChild<QDockWidget*>("depth_dock")},
              {std::max(static_cast<int>(0.22 * height()), kLegibleChartDock_px)}, Qt::Vertical);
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

void MainWindow::show_plan_overlay() {
  const Track* track = document_->empty() ? nullptr : &document_->track();
  const auto overlay = plan_overlay(plan_document_->evaluation(), track);
  plan_->canvas()->set_plan_overlay(overlay ? std::make_shared<const PlanOverlay>(*overlay)
                                            : nullptr);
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
