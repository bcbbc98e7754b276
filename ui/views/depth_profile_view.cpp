#include "views/depth_profile_view.hpp"

#include <QChart>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>

#include "models/colour_scheme.hpp"
#include "models/dive_document.hpp"
#include "models/series_sampling.hpp"
#include "models/text_format.hpp"
#include "window/step_trace.hpp"

namespace divenav::ui {

namespace {

constexpr int kModeCount = 4;
constexpr int kBandAlpha = 70;

QColor qt_colour(Rgb c, int alpha = 255) {
  return QColor(c.r, c.g, c.b, alpha);
}

void fill_series(QLineSeries* series, const SampledSeries& samples, double origin_s) {
  QList<QPointF> points;
  points.reserve(static_cast<qsizetype>(samples.t_s.size()));
  for (std::size_t i = 0; i < samples.t_s.size(); ++i) {
    points.append(QPointF((samples.t_s[i] - origin_s) / 60.0, samples.value[i]));
  }
  series->replace(points);
}

}  // namespace

DepthProfileView::DepthProfileView(DiveDocument* document, TimeCursor* cursor, QWidget* parent)
    : TimeChartView(cursor, parent), document_(document) {
  depth_axis_ = new QValueAxis(this);
  depth_axis_->setTitleText(tr("Depth (m)"));
  depth_axis_->setReverse(true);
  depth_axis_->setLabelFormat(QStringLiteral("%.0f"));
  chart()->addAxis(depth_axis_, Qt::AlignLeft);
  temperature_axis_ = new QValueAxis(this);
  // Short: a docked chart is about as tall as "Temperature (°C)" is long (the legend says it).
  temperature_axis_->setTitleText(tr("Temp. (°C)"));
  temperature_axis_->setLabelFormat(QStringLiteral("%.1f"));
  chart()->addAxis(temperature_axis_, Qt::AlignRight);

  depth_ = new QLineSeries(this);
  depth_->setName(tr("Depth"));
  depth_->setPen(QPen(QColor(20, 60, 130), 2.0));
  temperature_ = new QLineSeries(this);
  temperature_->setName(tr("Temperature"));
  temperature_->setPen(QPen(QColor(170, 110, 30), 1.2, Qt::DashLine));
  for (QLineSeries* series : {temperature_, depth_}) {
    chart()->addSeries(series);
    series->attachAxis(time_axis());
  }
  depth_->attachAxis(depth_axis_);
  temperature_->attachAxis(temperature_axis_);
  temperature_axis_->setLabelsColor(QColor(150, 95, 20));
  temperature_axis_->setTitleBrush(QColor(150, 95, 20));

  // Fast ascents are drawn over the depth line (paint_fast_ascents); this empty series only
  // gives them their legend entry, however many there are.
  fast_ascent_legend_ = new QLineSeries(this);
  fast_ascent_legend_->setName(tr("Ascent faster than 10 m/min"));
  fast_ascent_legend_->setPen(QPen(qt_colour(warning_colour()), 4.0));
  chart()->addSeries(fast_ascent_legend_);
  fast_ascent_legend_->attachAxis(time_axis());
  fast_ascent_legend_->attachAxis(depth_axis_);

  set_legend_beside_when_short(true);  // two entries; the planning mode's dock is short
  connect(this, &TimeChartView::visible_span_changed, this, &DepthProfileView::refill);
  // After the layout that changed the plot, not inside it: new ticks change the labels' width
  // and so the layout again, which Qt Charts does not expect from within its own.
  connect(
      chart(), &QChart::plotAreaChanged, this,
      [this](const QRectF& plot) {
        if (std::fabs(plot.height() - scaled_height_px_) < 1.0) return;
        scaled_height_px_ = plot.height();
        scale_value_axes();
      },
      Qt::QueuedConnection);
  connect(document_, &DiveDocument::changed, this, &DepthProfileView::on_document_changed);
  on_document_changed();
}

void DepthProfileView::on_document_changed() {
  const StepTrace step("depth view takes the dive");
  const auto& data = *document_->data();
  const Track& track = data.track;
  const DepthBands& bands = document_->views()->depth;
  const bool has_track = track.size() >= 2;
  fast_ascent_legend_->setVisible(has_track && !data.fast_ascents.empty());
  if (!has_track) {
    depth_->clear();
    temperature_->clear();
    set_unavailable_message(tr("No dive loaded."));
    return;
  }
  set_unavailable_message(bands.has_depth ? QString()
                                          : tr("Depth is not available for this log: it has no "
                                               "pressure or depth column."));
  const bool has_temperature = bands.temperature_c.has_value();
  temperature_->setVisible(has_temperature);
  temperature_axis_->setVisible(has_temperature);
  scale_value_axes();
  set_time_span(track.t_s.front(), track.t_s.back());
}

void DepthProfileView::scale_value_axes() {
  const DepthBands& bands = document_->views()->depth;
  if (document_->track().size() < 2) return;
  // About one label per 40 pixels of plot height (a docked chart is short).
  const double labels = std::clamp(chart()->plotArea().height() / 40.0, 2.0, 6.0);
  set_value_axis(depth_axis_, 0.0, bands.deepest_m * 1.08, nice_step(bands.deepest_m / labels));
  if (bands.temperature_c) {
    const auto [coldest, warmest] = *bands.temperature_c;
    const double step = nice_step((warmest - coldest + 1.0) / labels);
    set_value_axis(temperature_axis_, std::floor((coldest - 0.5) / step) * step,
                   std::ceil((warmest + 0.5) / step) * step, step);
    temperature_axis_->setLabelFormat(step < 1.0 ? QStringLiteral("%.1f") : QStringLiteral("%.0f"));
  }
}

void DepthProfileView::refill(double from_s, double to_s) {
  const Track& track = document_->track();
  if (track.size() < 2) return;
  const std::size_t buckets = bucket_count();
  fill_series(depth_, min_max_decimate(track.t_s, track.depth_m, from_s, to_s, buckets),
              time_origin_s());
  fill_series(temperature_, min_max_decimate(track.t_s, track.temp_c, from_s, to_s, buckets),
              time_origin_s());
}

void DepthProfileView::paint_bands(QPainter* painter, const QRectF& plot) {
  const Track& track = document_->track();
  const auto& mode_counts = document_->views()->depth.mode_counts;
  if (track.size() < 2 || mode_counts[0].size() != track.size() + 1) return;
  // One band colour per pixel column: the mode most samples in that column are in.
  int previous_mode = -1;
  double run_start = plot.left();
  const auto flush = [&](double x_end) {
    if (previous_mode > 0) {  // 0 = unknown: no band
      painter->fillRect(QRectF(run_start, plot.top(), x_end - run_start, plot.height()),
                        qt_colour(mode_colour(static_cast<MotionMode>(previous_mode)), kBandAlpha));
    }
  };
  for (double x = plot.left(); x < plot.right(); x += 1.0) {
    const std::size_t a = nearest_index(track.t_s, time_at_scene_x(x));
    const std::size_t b = std::max(a + 1, nearest_index(track.t_s, time_at_scene_x(x + 1.0)));
    int dominant = 0;
    unsigned most = 0;
    for (int m = 0; m < kModeCount; ++m) {
      const unsigned count = mode_counts[m][std::min(b, track.size())] - mode_counts[m][a];
      if (count > most) {
        most = count;
        dominant = m;
      }
    }
    if (dominant != previous_mode) {
      flush(x);
      previous_mode = dominant;
      run_start = x;
    }
  }
  flush(plot.right());
}

void DepthProfileView::paint_fast_ascents(QPainter* painter) {
  const auto& data = *document_->data();
  const Track& track = data.track;
  const Rgb c = warning_colour();
  painter->setPen(QPen(qt_colour(c), 4.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  for (const FastAscent& ascent : data.fast_ascents) {
    if (ascent.end_s < visible_from_s() || ascent.start_s > visible_to_s()) continue;
    const SampledSeries thin =
        min_max_decimate(track.t_s, track.depth_m, std::max(ascent.start_s, visible_from_s()),
                         std::min(ascent.end_s, visible_to_s()), 64);
    QPolygonF line;
    for (std::size_t i = 0; i < thin.t_s.size(); ++i) {
      line << chart()->mapToPosition(QPointF(minutes_of(thin.t_s[i]), thin.value[i]), depth_);
    }
    painter->drawPolyline(line);
  }
}

void DepthProfileView::paint_overlay(QPainter* painter, const QRectF& plot) {
  paint_fast_ascents(painter);
  // The band legend (the chart's own legend lists the series).
  const std::pair<MotionMode, QString> entries[] = {{MotionMode::kick, tr("kick")},
                                                    {MotionMode::glide, tr("glide")},
                                                    {MotionMode::rest, tr("rest")}};
  const QFontMetrics metrics = painter->fontMetrics();
  double x = plot.right() - 8;
  const double y = plot.bottom() - metrics.height() - 6;
  for (auto it = std::rbegin(entries); it != std::rend(entries); ++it) {
    const double width = metrics.horizontalAdvance(it->second);
    x -= width;
    painter->setPen(palette().color(QPalette::WindowText));
    painter->drawText(QPointF(x, y + metrics.ascent()), it->second);
    x -= 16;
    painter->fillRect(QRectF(x, y + 1, 12, metrics.height() - 2),
                      qt_colour(mode_colour(it->first), 160));
    x -= 12;
  }
  painter->drawText(QPointF(x - metrics.horizontalAdvance(tr("Bands:")), y + metrics.ascent()),
                    tr("Bands:"));
}

}  // namespace divenav::ui
