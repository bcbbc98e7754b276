#include "window/window_screenshot.hpp"

#include <QMessageBox>
#include <QTimer>

#include "main_window.hpp"
#include "window/draw_watch.hpp"
#include "window/plan_document.hpp"
#include "window/stall_watch.hpp"

namespace divenav::ui {

WindowScreenshot::WindowScreenshot(MainWindow& window, const StallWatch& stalls)
    : QObject(&window), window_(window), stalls_(stalls) {}

void WindowScreenshot::after_dive_drawn() {
  watch_ = new DrawWatch(window_.view_widgets(), this);
  deadline_ = new QTimer(this);
  deadline_->setSingleShot(true);
  connect(&window_, &MainWindow::load_finished, this, &WindowScreenshot::on_load_finished);
  connect(deadline_, &QTimer::timeout, this, [this] {
    emit failed(watch_->pending_names().join(", ") + " did not draw within " +
                QString::number(kDrawTimeout_ms / 1000) + " s of the dive loading");
  });
  connect(watch_, &DrawWatch::drawn, this, [this] {
    deadline_->stop();
    times_.drawn_s = stalls_.elapsed_ms() / 1000.0;
    settle_then_take();
  });
}

void WindowScreenshot::after_plan_evaluated() {
  connect(window_.plan_document(), &PlanDocument::evaluated, this, [this] {
    times_.drawn_s = stalls_.elapsed_ms() / 1000.0;
    settle_then_take();
  });
}

void WindowScreenshot::on_load_finished(bool ok) {
  if (!ok) {
    const QMessageBox* error = window_.error_dialog();
    emit failed(error ? error->windowTitle() + ": " + error->text()
                : window_.dive_choice_dialog()
                    ? QStringLiteral("the file holds several dives: give --dive N")
                    : QStringLiteral("loading was cancelled"));
    return;
  }
  times_.loaded_s = stalls_.elapsed_ms() / 1000.0;
  watch_->reset();
  deadline_->start(kDrawTimeout_ms);
}

void WindowScreenshot::settle_then_take() {
  // A plan being evaluated is drawn on the plan view: wait for it (once) before settling.
  if (window_.plan_document()->busy()) {
    connect(window_.plan_document(), &PlanDocument::evaluated, this,
            &WindowScreenshot::settle_then_take, Qt::SingleShotConnection);
    return;
  }
  QTimer::singleShot(kSettle_ms, this, &WindowScreenshot::take);
}

void WindowScreenshot::take() {
  emit taken(window_.grab().toImage(), times_);
}

}  // namespace divenav::ui
