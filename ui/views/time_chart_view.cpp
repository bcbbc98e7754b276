#include "views/time_chart_view.hpp"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QMouseEvent>
#include <QPainter>
#include <QValueAxis>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "models/colour_scheme.hpp"
#include "models/text_format.hpp"
#include "models/time_cursor.hpp"

namespace divenav::ui {

namespace {
constexpr double kZoomPerWheelStep = 1.25;
constexpr double kShortestSpan_s = 5.0;
}  // namespace

TimeChartView::TimeChartView(TimeCursor* cursor, QWidget* parent)
    : QChartView(new QChart(), parent), cursor_(cursor), time_axis_(new QValueAxis()) {
  setRenderHint(QPainter::Antialiasing, true);
  setRubberBand(QChartView::NoRubberBand);
  chart()->setBackgroundVisible(false);  // drawBackground paints it, with the bands
  chart()->setPlotAreaBackgroundVisible(false);
  chart()->setMargins(QMargins(4, 4, 4, 4));
  chart()->legend()->setAlignment(Qt::AlignTop);
  time_axis_->setTitleText(tr("Time since start (min)"));
  time_axis_->setLabelFormat(QStringLiteral("%.0f"));
  chart()->addAxis(time_axis_, Qt::AlignBottom);
  connect(cursor_, &TimeCursor::moved, this, [this] { viewport()->update(); });
  connect(chart(), &QChart::plotAreaChanged, this, [this](const QRectF& plot) {
    // Series are thinned to the plot's pixel width: refill when that width changes.
    if (std::fabs(plot.width() - filled_width_px_) >= 1.0) {
      filled_width_px_ = plot.width();
      apply_time_axis();
      emit visible_span_changed(from_s_, to_s_);
    }
    viewport()->update();
  });
  // A chart alone in a short dock (ChartStack shows one at a time there) still fits.
  setMinimumHeight(90);
}

void TimeChartView::set_time_span(double start_s, double end_s) {
  start_s_ = start_s;
  end_s_ = std::max(end_s, start_s + 1.0);
  change_visible_span(start_s_, end_s_, true);
}

void TimeChartView::set_visible_span(double from_s, double to_s) {
  change_visible_span(from_s, to_s, false);
}

void TimeChartView::change_visible_span(double from_s, double to_s, bool always) {
  const double span =
      std::clamp(to_s - from_s, std::min(kShortestSpan_s, end_s_ - start_s_), end_s_ - start_s_);
  from_s = std::clamp(from_s, start_s_, end_s_ - span);
  // Linked charts call each other: only a real change goes on.
  if (!always && from_s == from_s_ && from_s + span == to_s_) return;
  from_s_ = from_s;
  to_s_ = from_s + span;
  apply_time_axis();
  emit visible_span_changed(from_s_, to_s_);
  viewport()->update();
}

void TimeChartView::apply_time_axis() {
  const double span_min = (to_s_ - from_s_) / 60.0;
  // About one label per 90 pixels, whatever the width; decimals as fine as the step (a step of
  // half a minute printed without them reads "1 1 2 2").
  const double labels = std::clamp(chart()->plotArea().width() / 90.0, 2.0, 12.0);
  const double step = nice_step(span_min / labels);
  time_axis_->setLabelFormat(step < 0.1   ? QStringLiteral("%.2f")
                             : step < 1.0 ? QStringLiteral("%.1f")
                                          : QStringLiteral("%.0f"));
  set_value_axis(time_axis_, (from_s_ - start_s_) / 60.0, (to_s_ - start_s_) / 60.0, step);
}

void TimeChartView::set_unavailable_message(const QString& message) {
  unavailable_ = message;
  // Nothing to show: no axes either (numbers on an empty plot would be made up).
  const bool shown = message.isEmpty();
  for (QAbstractAxis* axis : chart()->axes()) axis->setVisible(shown);
  chart()->legend()->setVisible(shown);
  viewport()->update();
}

void TimeChartView::fit_legend() {
  QLegend* legend = chart()->legend();
  const QFontMetricsF metrics(legend->font());
  // Qt Charts' entry: a square marker about half the line height, then the label, with a few
  // pixels of margin around each.
  constexpr double kEntryMargins_px = 20.0;
  constexpr double kLegendMargins_px = 24.0;
  double row_px = kLegendMargins_px;
  double column_px = 0.0;  // the widest entry, when they stand one under the other
  for (const QLegendMarker* marker : legend->markers()) {
    if (!marker->isVisible()) continue;
    const double entry_px =
        metrics.horizontalAdvance(marker->label()) + metrics.height() + kEntryMargins_px;
    row_px += entry_px;
    column_px = std::max(column_px, entry_px + kLegendMargins_px);
  }
  // A short chart (the depth dock in the planning mode) keeps its height for the plot, whose
  // axis titles are elided below about 70 pixels: its legend goes beside it when the plot keeps
  // most of the width.
  constexpr int kShortChart_px = 200;
  const bool short_and_wide =
      legend_beside_when_short_ && height() < kShortChart_px && column_px <= 0.3 * width();
  const Qt::Alignment wanted = row_px <= width() && !short_and_wide ? Qt::AlignTop : Qt::AlignRight;
  if (legend->alignment() != wanted) legend->setAlignment(wanted);
}

void TimeChartView::resizeEvent(QResizeEvent* event) {
  fit_legend();
  QChartView::resizeEvent(event);
}

double TimeChartView::scene_x_of(double t_s) const {
  const QRectF plot = chart()->plotArea();
  return plot.left() + (t_s - from_s_) / (to_s_ - from_s_) * plot.width();
}

double TimeChartView::time_at_scene_x(double x) const {
  const QRectF plot = chart()->plotArea();
  return from_s_ + (x - plot.left()) / std::max(plot.width(), 1.0) * (to_s_ - from_s_);
}

std::size_t TimeChartView::bucket_count() const {
  return static_cast<std::size_t>(std::max(100.0, chart()->plotArea().width()));
}

void TimeChartView::paint_bands(QPainter*, const QRectF&) {}
void TimeChartView::paint_overlay(QPainter*, const QRectF&) {}

void TimeChartView::drawBackground(QPainter* painter, const QRectF& rect) {
  painter->fillRect(rect, palette().base());
  const QRectF plot = chart()->plotArea();
  painter->save();
  painter->setClipRect(plot);
  if (unavailable_.isEmpty()) paint_bands(painter, plot);
  painter->restore();
}

void TimeChartView::drawForeground(QPainter* painter, const QRectF&) {
  const QRectF plot = chart()->plotArea();
  painter->save();
  painter->setClipRect(plot.adjusted(-1, -1, 1, 1));
  if (!unavailable_.isEmpty()) {
    painter->fillRect(plot, QColor(245, 245, 245, 230));
    painter->setPen(palette().color(QPalette::WindowText));
    QFont font = painter->font();
    font.setPointSizeF(font.pointSizeF() * 1.05);
    painter->setFont(font);
    painter->drawText(plot.adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                      unavailable_);
    painter->restore();
    return;
  }
  paint_overlay(painter, plot);
  const double t = cursor_->time_s();
  if (t >= from_s_ && t <= to_s_) {
    const Rgb c = cursor_colour();
    const double x = scene_x_of(t);
    painter->setPen(QPen(QColor(c.r, c.g, c.b), 1.5));
    painter->drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    const QString label = QString::fromStdString(format_clock(t - start_s_));
    const QRectF box = painter->fontMetrics().boundingRect(label).adjusted(-3, -1, 3, 1);
    QRectF placed = box.translated(x + 4 - box.left(), plot.top() + 2 - box.top());
    if (placed.right() > plot.right()) placed.moveRight(x - 4);
    painter->fillRect(placed, QColor(255, 255, 255, 220));
    painter->drawText(placed, Qt::AlignCenter, label);
  }
  painter->restore();
}

void TimeChartView::move_cursor_to(const QPointF& view_position) {
  const QPointF scene = mapToScene(view_position.toPoint());
  cursor_->set_time_s(time_at_scene_x(scene.x()));
}

void TimeChartView::mousePressEvent(QMouseEvent* event) {
  const QPointF scene = mapToScene(event->position().toPoint());
  if (event->button() == Qt::LeftButton && chart()->plotArea().contains(scene) &&
      unavailable_.isEmpty()) {
    scrubbing_ = true;
    move_cursor_to(event->position());
    event->accept();
    return;
  }
  QChartView::mousePressEvent(event);
}

void TimeChartView::mouseMoveEvent(QMouseEvent* event) {
  if (scrubbing_) {
    move_cursor_to(event->position());
    event->accept();
    return;
  }
  QChartView::mouseMoveEvent(event);
}

void TimeChartView::mouseReleaseEvent(QMouseEvent* event) {
  if (scrubbing_ && event->button() == Qt::LeftButton) {
    scrubbing_ = false;
    event->accept();
    return;
  }
  QChartView::mouseReleaseEvent(event);
}

void TimeChartView::mouseDoubleClickEvent(QMouseEvent* event) {
  set_visible_span(start_s_, end_s_);
  event->accept();
}

void TimeChartView::wheelEvent(QWheelEvent* event) {
  const int delta = event->angleDelta().y();
  if (delta == 0) return;
  const double anchor = time_at_scene_x(mapToScene(event->position().toPoint()).x());
  const double factor = delta > 0 ? 1.0 / kZoomPerWheelStep : kZoomPerWheelStep;
  set_visible_span(anchor - (anchor - from_s_) * factor, anchor + (to_s_ - anchor) * factor);
  event->accept();
}

void set_value_axis(QValueAxis* axis, double low, double high, double step) {
  constexpr double kMostTicks = 24.0;
  if (!(high > low) || !(step > 0.0)) return;
  const double old_span = axis->max() - axis->min();
  // Coarse enough for the old range and the new one while they change over ...
  const double safe = std::max({step, old_span / kMostTicks, (high - low) / kMostTicks});
  if (axis->tickType() != QValueAxis::TicksDynamic || axis->tickInterval() < safe) {
    axis->setTickInterval(safe);
  }
  axis->setTickAnchor(0.0);
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setRange(low, high);
  axis->setTickInterval(std::max(step, (high - low) / kMostTicks));  // ... then the one wanted
}

void link_time_spans(TimeChartView* a, TimeChartView* b) {
  const auto follow = [](TimeChartView* from, TimeChartView* to) {
    QObject::connect(from, &TimeChartView::visible_span_changed, to,
                     [from, to](double low, double high) {
                       if (to->time_origin_s() == from->time_origin_s())
                         to->set_visible_span(low, high);
                     });
  };
  follow(a, b);
  follow(b, a);
}

}  // namespace divenav::ui
