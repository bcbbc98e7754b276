// MainWindow, opening a dive: the load job's start, progress and cancel, its outcome (the dive
// handed to the views, an error, a choice of dives) and the offer to restore an autosaved session.
// The composition root is main_window.cpp; file commands main_window_files.cpp.
#include "main_window.hpp"

#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <cstdio>
#include <utility>

#include "io/input_error.hpp"
#include "models/demo_cache.hpp"
#include "models/dive_document.hpp"
#include "models/dive_loader.hpp"
#include "models/session_file.hpp"
#include "models/time_cursor.hpp"
#include "views/plan_view.hpp"
#include "views/track_3d_view.hpp"
#include "window/load_job.hpp"
#include "window/plan_document.hpp"
#include "window/recent_files.hpp"
#include "window/session_autosave.hpp"
#include "window/session_keeper.hpp"
#include "window/step_trace.hpp"

namespace divenav::ui {

void MainWindow::open_path(const QString& path, const ProcessSettings& settings,
                           std::size_t dive_number) {
  const std::filesystem::path file(path.toStdString());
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

QMessageBox* MainWindow::error_dialog() const {
  return error_dialog_.data();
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

}  // namespace divenav::ui
