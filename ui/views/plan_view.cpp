#include "views/plan_view.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <cmath>

#include "models/dive_document.hpp"
#include "models/time_cursor.hpp"
#include "window/step_trace.hpp"

namespace divenav::ui {

namespace {
constexpr double kClickSlop_px = 4.0;
constexpr double kPickRadius_px = 15.0;
constexpr double kZoomPerWheelStep = 1.25;
}  // namespace

PlanCanvas::PlanCanvas(DiveDocument* document, TimeCursor* cursor, QWidget* parent)
    : QWidget(parent), document_(document), cursor_(cursor) {
  setMinimumSize(200, 160);
  setMouseTracking(false);
  setCursor(Qt::CrossCursor);
  connect(document_, &DiveDocument::changed, this, &PlanCanvas::fit);
  connect(cursor_, &TimeCursor::moved, this, qOverload<>(&QWidget::update));
}

void PlanCanvas::set_style(const PlanStyle& style) {
  style_ = style;
  update();
}

void PlanCanvas::set_plan_overlay(std::shared_ptr<const PlanOverlay> plan) {
  style_.plan = std::move(plan);
  update();
}

PlanLayout PlanCanvas::layout() const {
  return plan_layout(QRectF(rect()), *document_->data(), style_, font());
}

PlanFrame PlanCanvas::frame() const {
  const QRectF map = layout().map;
  if (zoomed_) {
    PlanFrame f = *zoomed_;
    f.rect = map;
    return f;
  }
  const PlanExtent& extent = document_->views()->plan;
  if (style_.plan)
    return fit_plan_frame(extent_with_plan(extent, !document_->empty(), *style_.plan), map);
  return fit_plan_frame(extent, map);
}

void PlanCanvas::fit() {
  zoomed_.reset();
  update();
}

void PlanCanvas::paintEvent(QPaintEvent*) {
  const StepTrace step("plan view paint");
  QPainter painter(this);
  text_boxes_ =
      paint_plan(painter, layout(), frame(), *document_->data(), style_, cursor_->time_s());
}

void PlanCanvas::resizeEvent(QResizeEvent*) {
  update();
}

void PlanCanvas::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  press_position_ = event->position();
  dragging_ = false;
}

void PlanCanvas::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::LeftButton)) return;
  const QPointF moved = event->position() - press_position_;
  if (!dragging_ && std::hypot(moved.x(), moved.y()) < kClickSlop_px) return;
  dragging_ = true;
  PlanFrame f = frame();
  f.centre_en_m -= Eigen::Vector2d(moved.x(), -moved.y()) * f.metres_per_px;
  zoomed_ = f;
  press_position_ = event->position();
  update();
}

void PlanCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  if (!dragging_) {
    if (const auto index =
            nearest_plan_sample(*document_->data(), frame(), event->position(), kPickRadius_px)) {
      cursor_->set_time_s(document_->track().t_s[*index]);
    }
  }
  dragging_ = false;
}

void PlanCanvas::mouseDoubleClickEvent(QMouseEvent*) {
  fit();
}

void PlanCanvas::wheelEvent(QWheelEvent* event) {
  const int delta = event->angleDelta().y();
  if (delta == 0) return;
  PlanFrame f = frame();
  const Eigen::Vector2d anchor = f.to_world(event->position());
  const double factor = delta > 0 ? 1.0 / kZoomPerWheelStep : kZoomPerWheelStep;
  f.metres_per_px *= factor;
  f.centre_en_m = anchor + (f.centre_en_m - anchor) * factor;
  zoomed_ = f;
  update();
  event->accept();
}

PlanView::PlanView(DiveDocument* document, TimeCursor* cursor, QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  auto* controls = new QHBoxLayout();
  controls->setContentsMargins(4, 2, 4, 0);
  controls->addWidget(new QLabel(tr("Grid:"), this));
  grid_box_ = new QComboBox(this);
  grid_box_->setObjectName("plan_grid");
  grid_box_->addItem(tr("metres from entry"), "metres");
  grid_box_->addItem(tr("latitude / longitude"), "latlon");
  controls->addWidget(grid_box_);
  controls->addSpacing(10);
  controls->addWidget(new QLabel(tr("95% ellipse every"), this));
  spacing_box_ = new QSpinBox(this);
  spacing_box_->setObjectName("ellipse_spacing");
  spacing_box_->setRange(5, 3600);
  spacing_box_->setSingleStep(15);
  spacing_box_->setSuffix(tr(" s"));
  spacing_box_->setValue(60);
  spacing_box_->setToolTip(
      tr("Spacing in dive time between the 95% position-uncertainty ellipses"));
  controls->addWidget(spacing_box_);
  controls->addSpacing(10);
  auto* fit = new QPushButton(tr("Fit"), this);
  fit->setToolTip(tr("Show the whole dive (double click in the plan does the same)"));
  controls->addWidget(fit);
  controls->addStretch(1);
  layout->addLayout(controls);
  canvas_ = new PlanCanvas(document, cursor, this);
  canvas_->setObjectName("plan_canvas");
  layout->addWidget(canvas_, 1);

  connect(fit, &QPushButton::clicked, canvas_, &PlanCanvas::fit);
  connect(grid_box_, &QComboBox::currentIndexChanged, this, [this] {
    PlanStyle style = canvas_->style();
    style.lat_lon_grid = grid_box_->currentData().toString() == "latlon";
    canvas_->set_style(style);
    emit settings_changed();
  });
  connect(spacing_box_, &QSpinBox::valueChanged, this, [this](int seconds) {
    PlanStyle style = canvas_->style();
    style.ellipse_spacing_s = seconds;
    canvas_->set_style(style);
    emit settings_changed();
  });
}

void PlanView::set_ellipse_spacing_s(double spacing_s) {
  spacing_box_->setValue(static_cast<int>(std::lround(spacing_s)));
}

void PlanView::set_lat_lon_grid(bool lat_lon) {
  grid_box_->setCurrentIndex(grid_box_->findData(lat_lon ? "latlon" : "metres"));
}

}  // namespace divenav::ui
