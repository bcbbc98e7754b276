#include "views/whole_row_scroll_area.hpp"

#include <QEvent>
#include <QScrollBar>
#include <algorithm>

namespace divenav::ui {

WholeRowScrollArea::WholeRowScrollArea(QWidget* parent) : QScrollArea(parent) {
  connect(verticalScrollBar(), &QScrollBar::valueChanged, this,
          &WholeRowScrollArea::snap_to_row_top);
}

void WholeRowScrollArea::set_content(QWidget* content) {
  setWidgetResizable(true);
  setWidget(content);
  content->installEventFilter(this);
}

std::vector<WholeRowScrollArea::Row> WholeRowScrollArea::rows() const {
  std::vector<Row> bands;
  const QWidget* content = widget();
  if (!content) return bands;
  for (const QWidget* child : content->findChildren<QWidget*>(Qt::FindDirectChildrenOnly)) {
    if (child->isHidden() || child->height() <= 0) continue;
    bands.push_back({child->y(), child->y() + child->height()});
  }
  std::sort(bands.begin(), bands.end(), [](const Row& a, const Row& b) { return a.top < b.top; });
  std::vector<Row> merged;
  for (const Row& band : bands) {
    if (!merged.empty() && band.top < merged.back().bottom) {
      merged.back().bottom = std::max(merged.back().bottom, band.bottom);
    } else {
      merged.push_back(band);
    }
  }
  return merged;
}

void WholeRowScrollArea::resizeEvent(QResizeEvent* event) {
  QScrollArea::resizeEvent(event);
  fit_whole_rows();
}

bool WholeRowScrollArea::eventFilter(QObject* watched, QEvent* event) {
  // The content re-lays out (a new dive, a wrap at a new width): its rows moved.
  if (watched == widget() && (event->type() == QEvent::Resize || event->type() == QEvent::Move))
    fit_whole_rows();
  return QScrollArea::eventFilter(watched, event);
}

void WholeRowScrollArea::snap_to_row_top(int value) {
  if (snapping_) return;
  snapping_ = true;
  // The row the view's top falls in: to its top, or the next row's when most of it is passed.
  for (const Row& row : rows()) {
    if (value > row.top && value < row.bottom) {
      const int snapped = value - row.top < row.bottom - value ? row.top : row.bottom;
      verticalScrollBar()->setValue(std::min(snapped, verticalScrollBar()->maximum()));
      break;
    }
  }
  snapping_ = false;
  fit_whole_rows();
}

void WholeRowScrollArea::fit_whole_rows() {
  const QWidget* content = widget();
  if (!content) return;
  const int top = verticalScrollBar()->value();
  const int height = contentsRect().height();  // the viewport's height without a margin
  if (content->height() <= height) {
    if (viewportMargins().bottom() != 0) setViewportMargins(0, 0, 0, 0);
    return;
  }
  // The lowest row that fits whole below the view's top.
  int last_bottom = top;
  for (const Row& row : rows()) {
    if (row.top >= top && row.bottom <= top + height)
      last_bottom = std::max(last_bottom, row.bottom);
  }
  // One row taller than the view: shown cut rather than not at all.
  const int margin = last_bottom > top ? top + height - last_bottom : 0;
  if (viewportMargins().bottom() != margin) setViewportMargins(0, 0, 0, margin);
}

}  // namespace divenav::ui
