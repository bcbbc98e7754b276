#include "views/track_3d_view.hpp"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include "models/dive_document.hpp"
#include "models/series_sampling.hpp"
#include "models/time_cursor.hpp"
#include "vtk/vtk_view_widget.hpp"

namespace divenav::ui {

namespace {
// Level of detail while the camera moves: dropped samples stay within this many pixels.
constexpr double kInteractiveTolerance_px = 1.0;
// Full resolution comes back this long after the last drag or wheel step.
constexpr int kSettleDelay_ms = 250;
}  // namespace

Track3dView::Track3dView(DiveDocument* document, TimeCursor* cursor, QWidget* parent)
    : QWidget(parent),
      document_(document),
      cursor_(cursor),
      scene_(std::make_unique<TrackScene>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  auto* controls = new QHBoxLayout();
  controls->setContentsMargins(4, 2, 4, 0);
  controls->addWidget(new QLabel(tr("Colour by:"), this));
  colouring_box_ = new QComboBox(this);
  colouring_box_->setObjectName("colouring");
  colouring_box_->addItem(tr("Motion mode"),
                          QString::fromStdString(colouring_name(TrackColouring::mode)));
  colouring_box_->addItem(tr("Time"), QString::fromStdString(colouring_name(TrackColouring::time)));
  colouring_box_->addItem(tr("Speed"),
                          QString::fromStdString(colouring_name(TrackColouring::speed)));
  colouring_box_->addItem(tr("Uncertainty (95%)"),
                          QString::fromStdString(colouring_name(TrackColouring::uncertainty)));
  controls->addWidget(colouring_box_);
  controls->addSpacing(12);
  controls->addWidget(new QLabel(tr("Depth exaggeration:"), this));
  exaggeration_box_ = new QDoubleSpinBox(this);
  exaggeration_box_->setObjectName("exaggeration");
  exaggeration_box_->setRange(1.0, 100.0);
  exaggeration_box_->setDecimals(0);
  exaggeration_box_->setPrefix(QStringLiteral("×"));
  exaggeration_box_->setToolTip(
      tr("Depth is drawn this many times larger than horizontal "
         "distances; the depth axis still reads true metres."));
  controls->addWidget(exaggeration_box_);
  controls->addSpacing(12);
  auto* reset = new QPushButton(tr("Reset view"), this);
  reset->setObjectName("reset_view");
  reset->setToolTip(tr("Look at the whole track again (R)"));
  reset->setShortcut(QKeySequence(Qt::Key_R));
  controls->addWidget(reset);
  controls->addStretch(1);
  auto* hint =
      new QLabel(tr("drag: rotate · wheel: zoom · shift-drag: pan · click: move cursor"), this);
  hint->setEnabled(false);
  controls->addWidget(hint);
  layout->addLayout(controls);

  vtk_ = new VtkViewWidget(this);
  vtk_->setObjectName("vtk_view");
  vtk_->render_window()->AddRenderer(scene_->renderer());
  layout->addWidget(vtk_, 1);

  settle_timer_ = new QTimer(this);
  settle_timer_->setSingleShot(true);
  settle_timer_->setInterval(kSettleDelay_ms);

  connect(colouring_box_, &QComboBox::currentIndexChanged, this, [this](int) {
    if (auto colouring =
            colouring_from_name(colouring_box_->currentData().toString().toStdString())) {
      scene_->set_colouring(*colouring);
      vtk_->request_render();
      emit settings_changed();
    }
  });
  connect(exaggeration_box_, &QDoubleSpinBox::valueChanged, this, [this](double factor) {
    if (factor == scene_->depth_exaggeration()) return;
    scene_->set_depth_exaggeration(factor);
    vtk_->request_render();
    emit settings_changed();
  });
  connect(reset, &QPushButton::clicked, this, &Track3dView::reset_view);
  vtk_->set_reduce_resolution_while_dragging(true);  // rotating a long track stays fluid
  connect(vtk_, &VtkViewWidget::interaction_started, this, &Track3dView::begin_interaction);
  connect(vtk_, &VtkViewWidget::interaction_finished, this, &Track3dView::end_interaction);
  connect(vtk_, &VtkViewWidget::clicked, this, &Track3dView::on_clicked);
  connect(settle_timer_, &QTimer::timeout, this, &Track3dView::settle);
  connect(document_, &DiveDocument::changed, this, &Track3dView::on_document_changed);
  connect(cursor_, &TimeCursor::moved, this, &Track3dView::on_cursor_moved);
  on_document_changed();
}

Track3dView::~Track3dView() = default;

void Track3dView::set_colouring(TrackColouring colouring) {
  const int index = colouring_box_->findData(QString::fromStdString(colouring_name(colouring)));
  if (index >= 0) colouring_box_->setCurrentIndex(index);
}

void Track3dView::set_depth_exaggeration(double factor) {
  exaggeration_box_->setValue(factor);
}

void Track3dView::reset_view() {
  scene_->reset_camera();
  vtk_->request_render();
}

void Track3dView::on_document_changed() {
  const auto& data = document_->data();
  const double suggested = suggested_depth_exaggeration(data->track);
  {
    const QSignalBlocker block(exaggeration_box_);
    exaggeration_box_->setValue(suggested);
  }
  // One geometry build (its level of detail is the costly part), with the new exaggeration.
  scene_->set_track(std::shared_ptr<const Track>(data, &data->track), suggested);
  on_cursor_moved(cursor_->time_s());
}

void Track3dView::on_cursor_moved(double time_s) {
  if (document_->empty()) return;
  scene_->set_cursor_index(nearest_index(document_->track().t_s, time_s));
  vtk_->request_render();
}

void Track3dView::begin_interaction() {
  settle_timer_->stop();
  if (!scene_->interactive()) scene_->set_interactive(true, kInteractiveTolerance_px);
}

void Track3dView::end_interaction() {
  settle_timer_->start();
}

void Track3dView::settle() {
  scene_->set_interactive(false);
  vtk_->request_render();
}

void Track3dView::on_clicked(int x_px, int y_px) {
  if (const auto index = scene_->pick(x_px, y_px)) {
    cursor_->set_time_s(document_->track().t_s[*index]);
  }
}

}  // namespace divenav::ui
