#pragma once
// The plan view widget: the plan picture (plan_painter.hpp) with its controls. The wheel zooms
// around the mouse, a drag pans, a click on the track moves the time cursor, a double click
// fits the whole dive again.
#include <QWidget>
#include <optional>
#include <vector>

#include "views/plan_painter.hpp"

class QComboBox;
class QSpinBox;

namespace divenav::ui {

class DiveDocument;
class TimeCursor;

class PlanCanvas : public QWidget {
  Q_OBJECT
 public:
  PlanCanvas(DiveDocument* document, TimeCursor* cursor, QWidget* parent = nullptr);

  [[nodiscard]] const PlanStyle& style() const { return style_; }
  void set_style(const PlanStyle& style);
  // The plan being edited, drawn over the dive (or alone); null removes it.
  void set_plan_overlay(std::shared_ptr<const PlanOverlay> plan);
  [[nodiscard]] PlanLayout layout() const;
  [[nodiscard]] PlanFrame frame() const;
  // Every text box of the last paint (none overlap), for tests.
  [[nodiscard]] const std::vector<QRectF>& text_boxes() const { return text_boxes_; }
  void fit();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  DiveDocument* document_;
  TimeCursor* cursor_;
  PlanStyle style_;
  std::optional<PlanFrame> zoomed_;  // unset: fitted to the dive
  QPointF press_position_;
  bool dragging_ = false;
  std::vector<QRectF> text_boxes_;
};

class PlanView : public QWidget {
  Q_OBJECT
 public:
  PlanView(DiveDocument* document, TimeCursor* cursor, QWidget* parent = nullptr);
  [[nodiscard]] PlanCanvas* canvas() const { return canvas_; }
  void set_ellipse_spacing_s(double spacing_s);
  void set_lat_lon_grid(bool lat_lon);

 signals:
  void settings_changed();

 private:
  PlanCanvas* canvas_;
  QComboBox* grid_box_;
  QSpinBox* spacing_box_;
};

}  // namespace divenav::ui
