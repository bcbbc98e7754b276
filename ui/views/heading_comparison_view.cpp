#include "views/heading_comparison_view.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "models/dive_document.hpp"
#include "models/series_sampling.hpp"
#include "views/curve_chart_view.hpp"

namespace divenav::ui {

namespace {

// Colour-blind-safe, one per method in the suite's order; truth is black and dashed.
const QColor kMethodColours[] = {QColor(230, 159, 0),  QColor(86, 180, 233),  QColor(0, 158, 115),
                                 QColor(213, 94, 0),   QColor(204, 121, 167), QColor(0, 114, 178),
                                 QColor(120, 120, 120)};

// Unwrapped, shifted by whole turns to start near `near_deg` (so the curves overlay).
std::vector<double> unwrapped_near(const std::vector<double>& heading_deg, double near_deg) {
  std::vector<double> out = unwrap_degrees(heading_deg);
  const auto first = std::find_if(out.begin(), out.end(), [](double v) { return !std::isnan(v); });
  if (first == out.end() || std::isnan(near_deg)) return out;
  const double turns = std::round((near_deg - *first) / 360.0);
  for (double& v : out) v += 360.0 * turns;
  return out;
}

bool is_reference(const MethodHeading& h) {
  return h.role == HeadingRole::method && h.reference;
}

std::vector<double> band_edge(const std::vector<double>& centre, const std::vector<double>& sigma,
                              double sign) {
  std::vector<double> out(centre.size());
  for (std::size_t i = 0; i < centre.size(); ++i) out[i] = centre[i] + sign * sigma[i];
  return out;
}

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
  auto* splitter = new QSplitter(Qt::Vertical, this);
  headings_ = new CurveChartView(cursor, splitter);
  headings_->setObjectName("heading_chart");
  residuals_ = new CurveChartView(cursor, splitter);
  residuals_->setObjectName("residual_chart");
  residuals_->set_robust_y_range(true);
  splitter->addWidget(headings_);
  splitter->addWidget(residuals_);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);
  layout->addWidget(splitter, 1);
  link_time_spans(headings_, residuals_);
  connect(band_box_, &QComboBox::currentIndexChanged, this, &HeadingComparisonView::rebuild);
  connect(document_, &DiveDocument::changed, this, &HeadingComparisonView::on_document_changed);
  on_document_changed();
}

QString HeadingComparisonView::note() const {
  return note_->text();
}

void HeadingComparisonView::on_document_changed() {
  const DiveData& data = *document_->data();
  const QSignalBlocker block(band_box_);
  band_box_->clear();
  int preferred = -1;
  for (const MethodHeading& h : data.headings) {
    if (h.sigma_deg.empty()) continue;
    if (is_reference(h) || (preferred < 0 && h.role == HeadingRole::track))
      preferred = band_box_->count();
    band_box_->addItem(QString::fromStdString(h.label));
  }
  band_box_->setCurrentIndex(std::max(preferred, 0));
  rebuild();
}

void HeadingComparisonView::rebuild() {
  const DiveData& data = *document_->data();
  if (data.track.size() < 2 || data.headings.empty()) {
    headings_->clear_curves(tr("No dive loaded."));
    residuals_->clear_curves(QString());
    note_->clear();
    return;
  }
  const double start_s = data.track.t_s.front();
  const double end_s = data.track.t_s.back();
  const std::string banded = band_box_->currentText().toStdString();
  const MethodHeading* reference = nullptr;
  for (const MethodHeading& h : data.headings) {
    if (h.role == HeadingRole::truth) reference = &h;
  }
  const bool against_truth = reference != nullptr;
  if (!reference) {
    for (const MethodHeading& h : data.headings) {
      if (is_reference(h)) reference = &h;
    }
  }

  std::vector<Curve> curves;
  double first_heading = std::nan("");
  for (std::size_t k = 0; k < data.headings.size(); ++k) {
    const MethodHeading& h = data.headings[k];
    Curve curve;
    curve.name = QString::fromStdString(h.label);
    curve.colour = h.role == HeadingRole::truth ? QColor(20, 20, 20)
                                                : kMethodColours[k % std::size(kMethodColours)];
    curve.style = h.role == HeadingRole::truth ? Qt::DashLine : Qt::SolidLine;
    curve.width = h.role == HeadingRole::truth ? 1.6 : 1.3;
    curve.t_s = h.t_s;
    curve.values = unwrapped_near(h.heading_deg, first_heading);
    if (std::isnan(first_heading)) {
      const auto first = std::find_if(curve.values.begin(), curve.values.end(),
                                      [](double v) { return !std::isnan(v); });
      if (first != curve.values.end()) first_heading = *first;
    }
    if (h.label == banded && h.sigma_deg.size() == h.heading_deg.size()) {
      curve.band_low = band_edge(curve.values, h.sigma_deg, -1.0);
      curve.band_high = band_edge(curve.values, h.sigma_deg, +1.0);
      curve.band_name = curve.name + tr(" ±1σ");
    }
    curves.push_back(std::move(curve));
  }
  headings_->set_curves(std::move(curves), tr("Heading (°, unwrapped: +360 per turn)"), start_s,
                        end_s);

  const bool has_methods =
      std::any_of(data.headings.begin(), data.headings.end(),
                  [](const MethodHeading& h) { return h.role == HeadingRole::method; });
  QString text;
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
    residuals_->hide();  // the note says why; an empty frame would only take space
    note_->setText(text);
    return;
  }
  residuals_->show();
  const std::vector<double> reference_unwrapped = unwrap_degrees(reference->heading_deg);
  std::vector<Curve> residual_curves;
  for (std::size_t k = 0; k < data.headings.size(); ++k) {
    const MethodHeading& h = data.headings[k];
    if (&h == reference || h.role == HeadingRole::truth) continue;
    Curve curve;
    curve.name = QString::fromStdString(h.label);
    curve.colour = kMethodColours[k % std::size(kMethodColours)];
    curve.width = 1.2;
    curve.t_s = h.t_s;
    curve.values.resize(h.heading_deg.size());
    for (std::size_t i = 0; i < h.heading_deg.size(); ++i) {
      const double truth = value_at(*reference->t_s, reference_unwrapped, (*h.t_s)[i]);
      curve.values[i] = wrap_180(h.heading_deg[i] - truth);
    }
    if (h.label == banded && h.sigma_deg.size() == h.heading_deg.size()) {
      curve.band_low = band_edge(std::vector<double>(h.sigma_deg.size(), 0.0), h.sigma_deg, -1.0);
      curve.band_high = band_edge(std::vector<double>(h.sigma_deg.size(), 0.0), h.sigma_deg, +1.0);
      curve.band_name = tr("±1σ claimed by %1").arg(curve.name);
    }
    residual_curves.push_back(std::move(curve));
  }
  const QString reference_name = QString::fromStdString(reference->label);
  residuals_->set_curves(std::move(residual_curves),
                         tr("Heading − %1 (°)").arg(against_truth ? tr("truth") : tr("smoother")),
                         start_s, end_s);
  text += against_truth
              ? tr("Residuals against the simulator's truth: a well-calibrated σ band holds about "
                   "68% of its method's error.")
              : tr("No truth for a real log: residuals are against the %1, the best estimate.")
                    .arg(reference_name);
  text += tr(" Click a legend entry to hide or show a curve.");
  note_->setText(text);
}

}  // namespace divenav::ui
