#include "views/track_3d_view.hpp"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <optional>

#include "models/dive_document.hpp"
#include "models/series_sampling.hpp"
#include "models/time_cursor.hpp"
#include "vtk/vtk_view_widget.hpp"
#include "window/step_trace.hpp"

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
  // The window's first widgets are these controls: their step includes Qt's style and font
  // database (about 50 ms in docs/benchmarks-ui.md), the VTK widget's its render window.
  std::optional<StepTrace> step(std::in_place, "3-D view: controls (the window's first widgets)");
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
  controls->addWidget(new QLabel(tr("Depth drawn"), this));
  exaggeration_box_ = new QDoubleSpinBox(this);
  exaggeration_box_->setObjectName("exaggeration");
  exaggeration_box_->setRange(1.0, 100.0);
  exaggeration_box_->setDecimals(0);
  exaggeration_box_->setPrefix(QStringLiteral("×"));
  exaggeration_box_->setToolTip(
      tr("A dive is usually far wider than it is deep: depth is drawn this many times larger "
         "than horizontal distances so its profile shows (chosen for each dive). The depth "
         "ruler still reads true metres; ×1 is true scale."));
  controls->addWidget(exaggeration_box_);
  controls->addSpacing(12);
  auto* reset = new QPushButton(tr("Reset view"), this);
  reset->setObjectName("reset_view");
  reset->setToolTip(tr("Look at the whole track again (R)"));
  reset->setShortcut(QKeySequence(Qt::Key_R));
  controls->addWidget(reset);
  controls->addStretch(1);
  layout->addLayout(controls);

  step.emplace("3-D view: VTK widget");
  vtk_ = new VtkViewWidget(this);
  vtk_->setObjectName("vtk_view");
  // A tooltip, not a label in the controls' row: that row must fit a narrow window.
  vtk_->setToolTip(tr("drag: rotate · wheel: zoom · shift-drag: pan · click: move the cursor"));
  scene_->attach(vtk_->render_window());
  layout->addWidget(vtk_, 1);
  step.reset();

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
  geometry_watcher_ = new QFutureWatcher<std::shared_ptr<const TrackGeometry>>(this);
  connect(geometry_watcher_, &QFutureWatcher<std::shared_ptr<const TrackGeometry>>::finished, this,
          &Track3dView::on_geometry_built);
  connect(exaggeration_box_, &QDoubleSpinBox::valueChanged, this, [this](double factor) {
    if (factor == wanted_exaggeration_) return;
    build_geometry(factor);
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

double Track3dView::depth_exaggeration() const {
  return wanted_exaggeration_;
}

bool Track3dView::building_geometry() const {
  return geometry_watcher_->isRunning();
}

void Track3dView::build_geometry(double factor) {
  wanted_exaggeration_ = factor;
  const auto data = document_->data();
  const auto current = scene_->geometry();
  if (data->track.size() == 0) {
    scene_->set_depth_exaggeration(factor);
    return;
  }
  // A 2-hour track's geometry takes about a second: built beside the GUI thread, shown when
  // ready (the previous one stays on screen meanwhile).
  geometry_watcher_->setFuture(QtConcurrent::run([data, current, factor] {
    return build_track_geometry(data->track, factor, current.get());
  }));
}

void Track3dView::on_geometry_built() {
  auto geometry = geometry_watcher_->result();
  // Only the newest request counts, and only for the dive still shown.
  if (!geometry || geometry->exaggeration != wanted_exaggeration_ ||
      geometry->points.size() != document_->track().size()) {
    return;
  }
  scene_->set_geometry(std::move(geometry));
  vtk_->request_render();
  emit geometry_changed();
}

void Track3dView::reset_view() {
  scene_->reset_camera();
  vtk_->request_render();
}

void Track3dView::on_document_changed() {
  const StepTrace step("3-D view takes the dive");
  const auto& data = document_->data();
  // The load job built the geometry (its level of detail is the costly part) at the exaggeration
  // suggested for this track.
  std::shared_ptr<const TrackGeometry> geometry = document_->views()->track_3d;
  wanted_exaggeration_ = geometry->exaggeration;
  {
    const QSignalBlocker block(exaggeration_box_);
    exaggeration_box_->setValue(wanted_exaggeration_);
  }
  scene_->set_track(std::shared_ptr<const Track>(data, &data->track), std::move(geometry));
  on_cursor_moved(cursor_->time_s());
  vtk_->request_render();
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
