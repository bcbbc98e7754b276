#pragma once
// A Qt Charts view with time (minutes since the dive start) along x, tied to the shared time
// cursor: a click or drag in the plot moves the cursor, the cursor is drawn as a vertical line,
// the wheel zooms time around the mouse, a double click shows the whole dive again. Subclasses
// fill the series for the visible time span (they thin long series to the pixel width) and may
// paint bands behind the plot. A view with nothing to show draws its reason instead.
#include <QChartView>
#include <QString>

class QValueAxis;

namespace divenav::ui {

class TimeCursor;

class TimeChartView : public QChartView {
  Q_OBJECT
 public:
  TimeChartView(TimeCursor* cursor, QWidget* parent = nullptr);

  // The dive's time span (track clock, s); resets the zoom to all of it.
  void set_time_span(double start_s, double end_s);
  [[nodiscard]] double visible_from_s() const { return from_s_; }
  [[nodiscard]] double visible_to_s() const { return to_s_; }
  void set_visible_span(double from_s, double to_s);
  [[nodiscard]] QValueAxis* time_axis() const { return time_axis_; }
  [[nodiscard]] double time_origin_s() const { return start_s_; }
  // Series x values are minutes since the dive start.
  [[nodiscard]] double minutes_of(double t_s) const { return (t_s - start_s_) / 60.0; }

  // A message drawn over an empty plot ("not available for this log: ...").
  void set_unavailable_message(const QString& message);
  [[nodiscard]] const QString& unavailable_message() const { return unavailable_; }

  // The legend above the plot when its entries fit one row there, else in a column on the right
  // (Qt Charts elides entries that do not fit, to "smoot..."). Called on resize; subclasses call
  // it when their series change.
  void fit_legend();
  // Also beside the plot when the chart is short (under 200 px) and the legend's column leaves
  // the plot most of the width: a chart of few entries, e.g. the depth profile in the planning
  // mode's short dock, whose axis titles would be elided by a legend above.
  void set_legend_beside_when_short(bool beside) { legend_beside_when_short_ = beside; }

  // Scene x of a track time, and back.
  [[nodiscard]] double scene_x_of(double t_s) const;
  [[nodiscard]] double time_at_scene_x(double x) const;

 signals:
  // The time span shown changed (zoom, pan, new dive): series need refilling.
  void visible_span_changed(double from_s, double to_s);

 protected:
  // Behind the series, inside the plot area (scene coordinates); default: nothing.
  virtual void paint_bands(QPainter* painter, const QRectF& plot_area);
  // On top of everything, inside the plot area, before the cursor; default: nothing.
  virtual void paint_overlay(QPainter* painter, const QRectF& plot_area);
  // Points along the x axis per pixel-wide bucket when thinning (for subclasses).
  [[nodiscard]] std::size_t bucket_count() const;

  void drawBackground(QPainter* painter, const QRectF& rect) override;
  void drawForeground(QPainter* painter, const QRectF& rect) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void move_cursor_to(const QPointF& view_position);
  void change_visible_span(double from_s, double to_s, bool always);
  void apply_time_axis();

  TimeCursor* cursor_;
  QValueAxis* time_axis_;
  QString unavailable_;
  double start_s_ = 0.0;
  double end_s_ = 1.0;
  double from_s_ = 0.0;
  double to_s_ = 1.0;
  bool scrubbing_ = false;
  double filled_width_px_ = 0.0;
  bool legend_beside_when_short_ = false;
};

// A value axis from `low` to `high` with a tick every `step` (anchored at 0). Qt Charts lays
// out the ticks at every range or interval change and makes a text item per tick: a new range
// set while the old, much smaller interval still holds creates tens of thousands of labels
// (minutes on the GUI thread). The changes are ordered so that no intermediate state has more
// than a few dozen ticks.
void set_value_axis(QValueAxis* axis, double low, double high, double step);

// Zooming or panning either chart does the same to the other (charts of the same dive).
void link_time_spans(TimeChartView* a, TimeChartView* b);

}  // namespace divenav::ui
