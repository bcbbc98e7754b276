#pragma once
// The DiveNav window: the 3-D track in the middle, plan view and summary on the right, the
// depth profile, Kalman comparison and signals below, the timeline at the bottom; all views
// follow one time cursor. Files load on a worker thread with a progress bar and a cancel
// button; a bad file shows its error (file:line:column) and leaves the current dive in place.
// Defined in three files: main_window.cpp (the composition root: views, docks, menus, planning
// mode, title, closing), main_window_loading.cpp (opening a dive and what comes of it) and
// main_window_files.cpp (the open/save/export dialogs, sessions and plans).
#include <QMainWindow>
#include <QPointer>
#include <QString>
#include <functional>
#include <memory>
#include <vector>

#include "models/dive_data.hpp"
#include "models/prepared_views.hpp"
#include "models/session_file.hpp"
#include "models/view_state.hpp"

class QInputDialog;
class QLabel;
class QMessageBox;
class QProgressBar;
class QPushButton;

namespace divenav::ui {

class DiveDocument;
class TimeCursor;
class Track3dView;
class PlanView;
class DepthProfileView;
class HeadingComparisonView;
class SignalsView;
class SummaryPanel;
class TimelineBar;
class LoadJob;
class RecentFiles;
class SessionKeeper;
class SessionAutosave;
class PlanDocument;
class PlanEditor;
struct LoadOutcome;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  // `restored`: the size and dock layout the user left last time (QSettings), and files opened
  // go to the recent list; `fresh`: the default layout, and the user's settings are neither read
  // nor written (screenshots look the same on every machine and leave no trace).
  enum class Layout { restored, fresh };
  explicit MainWindow(QWidget* parent = nullptr, Layout layout = Layout::restored);
  ~MainWindow() override;

  // Starts loading in the background (a log is processed with `settings`). `dive_number`
  // (1-based) picks a dive of a file that holds several; 0 asks the user when there are several.
  void open_path(const QString& path, const ProcessSettings& settings = {},
                 std::size_t dive_number = 0);
  void open_demo();
  [[nodiscard]] bool busy() const;
  void cancel_loading();

  // Throws std::runtime_error (the window shows it) when the file cannot be written.
  void save_session_to(const QString& path);
  void export_track_to(const QString& path);
  // Every view as a PNG in `directory` (the same pictures `divenav render` writes).
  void export_pictures_to(const QString& directory);
  [[nodiscard]] ViewState view_state() const;

  // Autosaving of the session (issue 14); a window opened for a screenshot does not autosave.
  void start_autosave();
  [[nodiscard]] SessionAutosave* autosave() const { return autosave_; }
  // At start: when the last run did not close cleanly, offers its autosaved session back
  // ("DiveNav did not close cleanly; restore the session from HH:MM?"). `ask` shows the
  // question, `accept` / `decline` answer it without one (tests, scripts). True when the
  // restore was started (then nothing else should be opened).
  enum class RestoreAnswer { ask, accept, decline };
  bool offer_restore(RestoreAnswer answer);

  [[nodiscard]] DiveDocument* document() const { return document_; }
  [[nodiscard]] TimeCursor* time_cursor() const { return cursor_; }
  [[nodiscard]] Track3dView* track_3d_view() const { return track_3d_; }
  [[nodiscard]] PlanView* plan_view() const { return plan_; }
  [[nodiscard]] DepthProfileView* depth_profile_view() const { return depth_; }
  [[nodiscard]] HeadingComparisonView* heading_view() const { return heading_; }
  [[nodiscard]] SignalsView* signals_view() const { return signals_; }
  [[nodiscard]] SummaryPanel* summary_panel() const { return summary_; }
  [[nodiscard]] TimelineBar* timeline() const { return timeline_; }
  [[nodiscard]] PlanDocument* plan_document() const { return plan_document_; }
  [[nodiscard]] PlanEditor* plan_editor() const { return plan_editor_; }

  // Planning mode (issue 13): the plan editor beside the plan view, which draws the plan.
  void set_planning_mode(bool on);
  void new_plan();
  // Reads and evaluates a divenav-plan in the background, and shows the planning mode.
  void open_plan(const QString& path);
  // Throws std::runtime_error naming the file when it cannot be written.
  void save_plan_to(const QString& path);
  // The evaluated plan's slate (PDF, and the same page as PNG beside it) and, when the route has
  // an origin, its GPX route — drawn and written on a worker thread; `plan_exported` tells when.
  void export_plan_to(const QString& slate_pdf);
  // Every widget that draws a view (the charts' viewports, the 3-D GL widget), e.g. to wait
  // until all have drawn.
  [[nodiscard]] std::vector<QWidget*> view_widgets() const;
  // The last error dialog shown (null once closed), for tests.
  [[nodiscard]] QMessageBox* error_dialog() const;
  // The "pick the dive" choice shown for a file of several dives (null once closed), for tests.
  [[nodiscard]] QInputDialog* dive_choice_dialog() const;

 signals:
  void load_finished(bool succeeded);
  void plan_exported(const QString& error);  // empty on success

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void show_loading(const QString& what);
  void on_job_finished(const LoadOutcome& outcome);
  void show_progress(double fraction, const QString& stage);
  void apply_loaded(std::shared_ptr<DiveData> data, std::shared_ptr<const PreparedViews> views);
  // Runs `action`; an exception is shown as an error titled `title`, with its reason.
  void run_or_show_error(const QString& title, const std::function<void()>& action);
  void show_error(const QString& title, const QString& message);
  void ask_which_dive(const QString& path, const QStringList& choices);
  void apply_view_state(const ViewState& state);
  void build_menus();
  void build_docks();
  void size_docks();
  void size_planner();
  void update_title();
  void choose_and_open();
  void choose_and_open_folder();
  void choose_and_import();
  void save_session();
  void save_session_as();
  void choose_and_export_track();
  void choose_and_export_pictures();
  void show_shortcuts();
  void mark_modified();
  void choose_and_open_plan();
  void save_plan();
  void save_plan_as();
  void choose_and_export_plan();
  void show_plan_overlay();
  [[nodiscard]] SessionExtras session_extras() const;

  DiveDocument* document_;
  TimeCursor* cursor_;
  Track3dView* track_3d_ = nullptr;
  PlanView* plan_ = nullptr;
  DepthProfileView* depth_ = nullptr;
  HeadingComparisonView* heading_ = nullptr;
  SignalsView* signals_ = nullptr;
  SummaryPanel* summary_ = nullptr;
  TimelineBar* timeline_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* progress_label_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  LoadJob* job_ = nullptr;
  RecentFiles* recent_ = nullptr;
  SessionKeeper* session_ = nullptr;
  SessionAutosave* autosave_ = nullptr;
  PlanDocument* plan_document_ = nullptr;
  PlanEditor* plan_editor_ = nullptr;
  bool restoring_ = false;  // the load running is of the autosave left by a crash
  Layout layout_;
  bool docks_sized_ = false;  // restored from the settings, or sized at the first show
  QPointer<QMessageBox> error_dialog_;
  QPointer<QInputDialog> dive_dialog_;
  ProcessSettings load_settings_;  // of the load running, to reload with the dive picked
};

}  // namespace divenav::ui
