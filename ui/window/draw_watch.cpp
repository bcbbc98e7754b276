#include "window/draw_watch.hpp"

#include <QEvent>
#include <QOpenGLWidget>

namespace divenav::ui {

DrawWatch::DrawWatch(std::vector<QWidget*> widgets, QObject* parent) : QObject(parent) {
  for (QWidget* widget : widgets) {
    widgets_.emplace_back(widget);
    if (auto* gl = qobject_cast<QOpenGLWidget*>(widget)) {
      // A GL widget's picture is only on screen once its frame is swapped.
      connect(gl, &QOpenGLWidget::frameSwapped, this, [this, gl] { tick(gl); });
    } else {
      widget->installEventFilter(this);
    }
  }
}

void DrawWatch::reset() {
  pending_.clear();
  for (const QPointer<QWidget>& widget : widgets_) {
    // A dock behind another's tab counts as visible but is never painted: only what shows.
    if (widget && widget->isVisible() && !widget->visibleRegion().isEmpty()) {
      pending_.insert(widget.data());
      widget->update();
    }
  }
  armed_ = true;
  if (pending_.isEmpty()) emit drawn();
}

bool DrawWatch::all_drawn() const {
  return armed_ && pending_.isEmpty();
}

QStringList DrawWatch::pending_names() const {
  QStringList names;
  for (QWidget* widget : pending_) {
    QWidget* named = widget;
    while (named && named->objectName().isEmpty()) named = named->parentWidget();
    names << (named ? named->objectName() : QStringLiteral("?"));
  }
  return names;
}

bool DrawWatch::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Paint) {
    // Ticked after the paint itself ran (the filter sees the event first).
    auto* widget = static_cast<QWidget*>(watched);
    QMetaObject::invokeMethod(
        this, [this, widget] { tick(widget); }, Qt::QueuedConnection);
  }
  return false;
}

void DrawWatch::tick(QWidget* widget) {
  if (!armed_ || !pending_.remove(widget)) return;
  if (pending_.isEmpty()) emit drawn();
}

}  // namespace divenav::ui
