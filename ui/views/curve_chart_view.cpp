#include "views/curve_chart_view.hpp"

#include <QAreaSeries>
#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScopedValueRollback>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>

#include "models/series_sampling.hpp"
#include "models/text_format.hpp"

namespace divenav::ui {

CurveChartView::CurveChartView(TimeCursor* cursor, QWidget* parent)
    : TimeChartView(cursor, parent), y_axis_(new QValueAxis(this)) {
  chart()->addAxis(y_axis_, Qt::AlignLeft);
  connect(this, &TimeChartView::visible_span_changed, this, &CurveChartView::refill);
}

void CurveChartView::remove_series() {
  chart()->removeAllSeries();  // deletes them
  lines_.clear();
  bands_.clear();
}

void CurveChartView::clear_curves(const QString& reason) {
  remove_series();
  curves_.clear();
  set_unavailable_message(reason);
}

void CurveChartView::set_fixed_y_range(double low, double high) {
  fixed_y_ = true;
  y_axis_->setRange(low, high);
}

void CurveChartView::set_curves(std::vector<Curve> curves, const QString& y_title, double start_s,
                                double end_s) {
  remove_series();
  curves_ = std::move(curves);
  y_axis_->setTitleText(y_title);
  for (const Curve& curve : curves_) {
    QAreaSeries* band = nullptr;
    if (curve.band_sigma) {
      band = new QAreaSeries(new QLineSeries(), new QLineSeries());
      band->upperSeries()->setParent(band);  // the area series does not own its edges
      band->lowerSeries()->setParent(band);
      band->setName(curve.band_name);
      QColor fill = curve.colour;
      fill.setAlpha(45);
      band->setBrush(fill);
      band->setPen(Qt::NoPen);
      chart()->addSeries(band);
      band->attachAxis(time_axis());
      band->attachAxis(y_axis_);
    }
    bands_.push_back(band);
  }
  for (const Curve& curve : curves_) {
    auto* line = new QLineSeries();
    line->setName(curve.name);
    line->setPen(QPen(curve.colour, curve.width, curve.style));
    chart()->addSeries(line);
    line->attachAxis(time_axis());
    line->attachAxis(y_axis_);
    lines_.push_back(line);
  }
  make_legend_toggle();
  fit_legend();
  set_unavailable_message(QString());
  set_time_span(start_s, end_s);
}

void CurveChartView::make_legend_toggle() {
  for (QLegendMarker* marker : chart()->legend()->markers()) {
    connect(marker, &QLegendMarker::clicked, this, [marker] {
      QAbstractSeries* series = marker->series();
      series->setVisible(!series->isVisible());
      marker->setVisible(true);  // hiding a series hides its entry too: keep it, greyed
      const qreal alpha = series->isVisible() ? 1.0 : 0.4;
      QColor label = marker->labelBrush().color();
      label.setAlphaF(alpha);
      marker->setLabelBrush(label);
      QBrush swatch = marker->brush();
      QColor colour = swatch.color();
      colour.setAlphaF(alpha);
      swatch.setColor(colour);
      marker->setBrush(swatch);
    });
  }
}

void CurveChartView::refill(double from_s, double to_s) {
  // Attaching axes while set_curves builds the series moves the plot area: not ready yet.
  if (lines_.size() != curves_.size() || bands_.size() != curves_.size()) return;
  // The new y range can widen the axis labels and so narrow the plot, which asks for a refill
  // again from inside this one: the buckets of the width being replaced are close enough, and
  // following them could go back and forth between two widths.
  if (refilling_) return;
  const QScopedValueRollback<bool> guard(refilling_, true);
  const std::size_t buckets = bucket_count();
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  std::vector<double> visible;
  const auto extend = [&](double v) {
    if (std::isfinite(v)) {
      low = std::min(low, v);
      high = std::max(high, v);
      if (robust_y_) visible.push_back(v);
    }
  };
  for (std::size_t k = 0; k < curves_.size(); ++k) {
    const Curve& curve = curves_[k];
    const SampledSeries thin = min_max_decimate(*curve.t_s, *curve.values, from_s, to_s, buckets);
    QList<QPointF> points;
    points.reserve(static_cast<qsizetype>(thin.t_s.size()));
    for (std::size_t i = 0; i < thin.t_s.size(); ++i) {
      points.append(QPointF(minutes_of(thin.t_s[i]), thin.value[i]));
      extend(thin.value[i]);
    }
    lines_[k]->replace(points);
    if (QAreaSeries* band = bands_[k]) {
      const SampledBand thin_band =
          band_decimate(*curve.t_s, curve.band_around_zero ? nullptr : curve.values.get(),
                        *curve.band_sigma, from_s, to_s, buckets);
      QList<QPointF> lower;
      QList<QPointF> upper;
      for (std::size_t i = 0; i < thin_band.t_s.size(); ++i) {
        lower.append(QPointF(minutes_of(thin_band.t_s[i]), thin_band.low[i]));
        upper.append(QPointF(minutes_of(thin_band.t_s[i]), thin_band.high[i]));
        extend(thin_band.low[i]);
        extend(thin_band.high[i]);
      }
      band->lowerSeries()->replace(lower);
      band->upperSeries()->replace(upper);
    }
  }
  if (fixed_y_ || !std::isfinite(low)) return;
  if (robust_y_ && visible.size() > 100) {
    const auto at = [&](double fraction) {
      const auto k = static_cast<std::ptrdiff_t>(fraction * (visible.size() - 1));
      std::nth_element(visible.begin(), visible.begin() + k, visible.end());
      return visible[static_cast<std::size_t>(k)];
    };
    low = at(0.01);
    high = at(0.99);
  }
  const double margin = std::max(0.05 * (high - low), 1e-6);
  const double labels = std::clamp(chart()->plotArea().height() / 40.0, 2.0, 8.0);
  const double step = nice_step((high - low + 2 * margin) / labels);
  // The range ends between ticks, not on one: a label at the plot's bottom corner would sit on
  // the time axis's first label.
  double bottom = low - margin;
  double top = high + margin;
  const auto clear_of_tick = [step](double edge, double direction) {
    const double nearest = std::round(edge / step) * step;
    return std::fabs(edge - nearest) < 0.3 * step ? nearest + direction * 0.3 * step : edge;
  };
  bottom = clear_of_tick(bottom, -1.0);
  top = clear_of_tick(top, 1.0);
  set_value_axis(y_axis_, bottom, top, step);
  y_axis_->setLabelFormat(step < 1.0 ? QStringLiteral("%.1f") : QStringLiteral("%.0f"));
}

}  // namespace divenav::ui
