#include "views/take_when_shown.hpp"

#include <QDockWidget>
#include <QEvent>
#include <QWidget>
#include <utility>

namespace divenav::ui {

TakeWhenShown::TakeWhenShown(QWidget* view, std::function<void()> take)
    : QObject(view), view_(view), take_(std::move(take)) {
  view_->installEventFilter(this);
}

void TakeWhenShown::request() {
  // Out of sight in a shown window: later. A view never shown (alone, or its window not shown
  // yet) takes it now, so that what it holds is always the document's dive once shown. A dock
  // behind another's tab stays "visible" to Qt but has no visible region.
  if (view_->window()->isVisible() && (!view_->isVisible() || view_->visibleRegion().isEmpty())) {
    pending_ = true;
    follow_dock();
    return;
  }
  pending_ = false;
  take_();
}

void TakeWhenShown::follow_dock() {
  QWidget* parent = view_->parentWidget();
  while (parent && !qobject_cast<QDockWidget*>(parent)) parent = parent->parentWidget();
  auto* dock = qobject_cast<QDockWidget*>(parent);
  if (!dock || dock == followed_dock_) return;
  followed_dock_ = dock;
  // Emitted when the dock's tab is selected, as well as when it is shown.
  connect(dock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (visible) take_if_pending();
  });
}

void TakeWhenShown::take_if_pending() {
  if (!pending_) return;
  pending_ = false;
  take_();
}

bool TakeWhenShown::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_ && event->type() == QEvent::Show) take_if_pending();
  return QObject::eventFilter(watched, event);
}

}  // namespace divenav::ui
