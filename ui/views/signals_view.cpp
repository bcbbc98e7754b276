#include "views/signals_view.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "models/dive_document.hpp"
#include "models/prepared_views.hpp"
#include "views/chart_stack.hpp"
#include "views/curve_chart_view.hpp"
#include "views/take_when_shown.hpp"
#include "window/step_trace.hpp"

namespace divenav::ui {

namespace {

const QColor kAxisColours[] = {QColor(214, 39, 40), QColor(44, 160, 44), QColor(31, 119, 180)};
const char* const kAxisNames[] = {"x (forward)", "y (left)", "z (up)"};

}  // namespace

SignalsView::SignalsView(DiveDocument* document, TimeCursor* cursor, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  note_ = new QLabel(this);
  note_->setObjectName("signals_note");
  note_->setWordWrap(true);
  stack_ = new ChartStack(this);
  axes_ = new CurveChartView(cursor, stack_);
  axes_->setObjectName("accel_axes_chart");
  filtered_ = new CurveChartView(cursor, stack_);
  filtered_->setObjectName("accel_filtered_chart");
  magnitude_ = new CurveChartView(cursor, stack_);
  magnitude_->setObjectName("accel_magnitude_chart");
  stack_->add_chart(axes_, tr("Raw axes"));
  stack_->add_chart(filtered_, tr("Band-passed axes"));
  stack_->add_chart(magnitude_, tr("Magnitude"));
  auto* top = new QHBoxLayout();
  top->addWidget(note_, 1);
  top->addWidget(stack_->chooser(), 0, Qt::AlignTop);
  layout->insertLayout(0, top);
  layout->addWidget(stack_, 1);
  link_time_spans(axes_, filtered_);
  link_time_spans(filtered_, magnitude_);
  hand_over_ = new TakeWhenShown(this, [this] { on_document_changed(); });
  connect(document_, &DiveDocument::changed, hand_over_, &TakeWhenShown::request);
  on_document_changed();
}

QString SignalsView::note() const {
  return note_->text();
}

void SignalsView::on_document_changed() {
  const StepTrace step("signals view takes the dive");
  const DiveData& data = *document_->data();
  if (!data.log || data.log->size() < 2 || !document_->views()->sensor.t_s) {
    const QString reason =
        data.track.size() == 0
            ? tr("No dive loaded.")
            : tr("Sensor signals are not available for this input: it is a track without its "
                 "sensor log (open the log itself, or a session whose log is still in place).");
    axes_->clear_curves(reason);
    filtered_->clear_curves(QString());
    magnitude_->clear_curves(QString());
    stack_->set_available(filtered_, false);
    stack_->set_available(magnitude_, false);
    note_->clear();
    return;
  }
  stack_->set_available(filtered_, true);
  stack_->set_available(magnitude_, true);
  const SensorLog& log = *data.log;
  const RawSignals& prepared = document_->views()->sensor;
  std::vector<Curve> raw;
  for (int axis = 0; axis < 3; ++axis) {
    Curve curve;
    curve.name = tr("a%1").arg(kAxisNames[axis]);
    curve.colour = kAxisColours[axis];
    curve.width = 1.0;
    curve.t_s = prepared.t_s;
    curve.values = prepared.accel_mps2[axis];
    raw.push_back(std::move(curve));
  }
  Curve magnitude;
  magnitude.name = tr("|a| raw");
  magnitude.colour = QColor(150, 150, 150);
  magnitude.width = 1.0;
  magnitude.t_s = prepared.t_s;
  magnitude.values = prepared.magnitude_mps2;
  std::vector<Curve> band;
  std::vector<Curve> magnitudes{std::move(magnitude)};
  int axis = 0;
  for (const SignalSeries& series : data.filtered_signals) {
    Curve curve;
    curve.name = QString::fromStdString(series.name);
    curve.t_s = series.t_s;
    // Shared with the DiveData (aliasing its ownership), not copied.
    curve.values = std::shared_ptr<const std::vector<double>>(document_->data(), &series.value);
    curve.width = 1.2;
    if (series.group == SignalGroup::axes) {
      curve.colour = kAxisColours[axis++ % 3];
      band.push_back(std::move(curve));
    } else {
      curve.colour = magnitudes.size() == 1 ? QColor(148, 103, 189) : QColor(20, 20, 20);
      curve.width = magnitudes.size() == 1 ? 1.2 : 2.0;
      magnitudes.push_back(std::move(curve));
    }
  }
  const double start_s = data.track.size() ? data.track.t_s.front() : log.t_s.front();
  const double end_s = data.track.size() ? data.track.t_s.back() : log.t_s.back();
  axes_->set_curves(std::move(raw), tr("Raw (m/s²)"), start_s, end_s);
  if (band.empty()) {
    filtered_->clear_curves(
        tr("Band-passed signals are not available for this log: it has too few "
           "samples for the seed's 6.7 s filters."));
  } else {
    filtered_->set_curves(std::move(band), tr("0.5–4 Hz (m/s²)"), start_s, end_s);
  }
  magnitude_->set_curves(std::move(magnitudes), tr("|a| (m/s²)"), start_s, end_s);
  note_->setText(
      tr("Accelerometer in device axes (seed §3, Figures 4–7). Raw: about +9.8 m/s² on "
         "the axis pointing up at rest. Band-passed 0.5–4 Hz (zero phase): gravity and "
         "noise removed, the fin kicks remain. The first and last seconds, where the "
         "filters depend on edge padding, are left out."));
}

}  // namespace divenav::ui
