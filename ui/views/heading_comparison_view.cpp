#include "views/heading_comparison_view.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "models/dive_document.hpp"
#include "models/view_preparation.hpp"
#include "views/chart_stack.hpp"
#include "views/curve_chart_view.hpp"
#include "views/take_when_shown.hpp"
#include "window/step_trace.hpp"

namespace divenav::ui {

namespace {

// Colour-blind-safe, one per method in the suite's order; truth is black and dashed.
const QColor kMethodColours[] = {QColor(230, 159, 0),  QColor(86, 180, 233),  QColor(0, 158, 115),
                                 QColor(213, 94, 0),   QColor(204, 121, 167), QColor(0, 114, 178),
                                 QColor(120, 120, 120)};

}  // namespace

HeadingComparisonView::HeadingComparisonView(DiveDocument* document, TimeCursor* cursor,
                                             QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* top = new QHBoxLayout();
  note_ = new QLabel(this);
  note_->setObjectName("heading_note");
  note_->setWordWrap(true);
  note_->setTextFormat(Qt::PlainText);
  top->addWidget(note_, 1);
  top->addWidget(new QLabel(tr("±1σ band of:"), this));
  band_box_ = new QComboBox(this);
  band_box_->setObjectName("heading_band");
  top->addWidget(band_box_);
  layout->addLayout(top);
  stack_ = new ChartStack(this);
  headings_ = new CurveChartView(cursor, stack_);
  headings_->setObjectName("heading_chart");
  residuals_ = new CurveChartView(cursor, stack_);
  residuals_->setObjectName("residual_chart");
  residuals_->set_robust_y_range(true);
  stack_->add_chart(headings_, tr("Headings"), 3);
  stack_->add_chart(residuals_, tr("Residuals"), 2);
  top->addWidget(stack_->chooser());
  layout->addWidget(stack_, 1);
  link_time_spans(headings_, residuals_);
  connect(band_box_, &QComboBox::currentIndexChanged, this, &HeadingComparisonView::rebuild);
  hand_over_ = new TakeWhenShown(this, [this] { on_document_changed(); });
  connect(document_, &DiveDocument::changed, hand_over_, &TakeWhenShown::request);
  on_document_changed();
}

QString HeadingComparisonView::note() const {
  return note_->text();
}

void HeadingComparisonView::on_document_changed() {
  const StepTrace step("heading view takes the dive");
  const DiveData& data = *document_->data();
  const QSignalBlocker block(band_box_);
  band_box_->clear();
  int preferred = -1;
  for (const MethodHeading& h : data.headings) {
    if (h.sigma_deg.empty()) continue;
    if (is_reference_heading(h) || (preferred < 0 && h.role == HeadingRole::track))
      preferred = band_box_->count();
    band_box_->addItem(QString::fromStdString(h.label));
  }
  band_box_->setCurrentIndex(std::max(preferred, 0));
  rebuild();
}

void HeadingComparisonView::rebuild() {
  const DiveData& data = *document_->data();
  const HeadingCurves& prepared = document_->views()->heading;
  if (data.track.size() < 2 || data.headings.empty() ||
      prepared.unwrapped_deg.size() != data.headings.size()) {
    headings_->clear_curves(tr("No dive loaded."));
    residuals_->clear_curves(QString());
    stack_->set_available(residuals_, false);
    note_->clear();
    return;
  }
  const double start_s = data.track.t_s.front();
  const double end_s = data.track.t_s.back();
  const std::string banded = band_box_->currentText().toStdString();
  const MethodHeading* reference =
      prepared.reference >= 0 ? &data.headings[static_cast<std::size_t>(prepared.reference)]
                              : nullptr;

  std::vector<Curve> curves;
  for (std::size_t k = 0; k < data.headings.size(); ++k) {
    const MethodHeading& h = data.headings[k];
    Curve curve;
    curve.name = QString::fromStdString(h.label);
    curve.colour = h.role == HeadingRole::truth ? QColor(20, 20, 20)
                                                : kMethodColours[k % std::size(kMethodColours)];
    curve.style = h.role == HeadingRole::truth ? Qt::DashLine : Qt::SolidLine;
    curve.width = h.role == HeadingRole::truth ? 1.6 : 1.3;
    curve.t_s = h.t_s;
    curve.values = prepared.unwrapped_deg[k];
    if (h.label == banded && prepared.sigma_deg[k]) {
      curve.band_sigma = prepared.sigma_deg[k];
      curve.band_name = curve.name + tr(" ±1σ");
    }
    curves.push_back(std::move(curve));
  }
  // Short axis titles: a docked chart is not much taller than they are long (the note says more).
  headings_->set_curves(std::move(curves), tr("Heading (°)"), start_s, end_s);

  const bool has_methods =
      std::any_of(data.headings.begin(), data.headings.end(),
                  [](const MethodHeading& h) { return h.role == HeadingRole::method; });
  QString text = tr("Headings unwrapped (+360° per turn). ");
  if (!has_methods) {
    text =
        tr("Per-method headings (raw gyro, compass, linear Kalman filter, EKF, smoother) are not "
           "available for this input: they are computed from the sensor log, and this is a "
           "track without its log. Shown: the track's heading. ");
  } else if (!data.headings_absolute) {
    text =
        tr("No usable magnetometer: every heading is relative to the start (0° = the initial "
           "heading), and the compass is absent. ");
  }
  if (!reference) {
    residuals_->clear_curves(
        tr("Residuals need a reference heading: the simulator's truth (simulated "
           "dives) or the smoother of the per-method comparison. Neither is "
           "available for this input."));
    // The note says why; an empty frame would only take space.
    stack_->set_available(residuals_, false);
    note_->setText(text);
    return;
  }
  stack_->set_available(residuals_, true);
  std::vector<Curve> residual_curves;
  for (std::size_t k = 0; k < data.headings.size(); ++k) {
    if (!prepared.residual_deg[k]) continue;  // the reference itself, or the truth
    const MethodHeading& h = data.headings[k];
    Curve curve;
    curve.name = QString::fromStdString(h.label);
    curve.colour = kMethodColours[k % std::size(kMethodColours)];
    curve.width = 1.2;
    curve.t_s = h.t_s;
    curve.values = prepared.residual_deg[k];
    if (h.label == banded && prepared.sigma_deg[k]) {
      curve.band_sigma = prepared.sigma_deg[k];
      curve.band_around_zero = true;
      curve.band_name = tr("±1σ claimed by %1").arg(curve.name);
    }
    residual_curves.push_back(std::move(curve));
  }
  const QString reference_name = QString::fromStdString(reference->label);
  residuals_->set_curves(std::move(residual_curves), tr("Error (°)"), start_s, end_s);
  text += prepared.against_truth
              ? tr("Residuals (error): heading − the simulator's truth; a well-calibrated σ "
                   "band holds about 68% of its method's error.")
              : tr("No truth for a real log: residuals (error) are heading − the %1, the best "
                   "estimate.")
                    .arg(reference_name);
  text += tr(" Click a legend entry to hide or show a curve.");
  note_->setText(text);
}

}  // namespace divenav::ui
