#include "views/plan_legend.hpp"

#include <QObject>
#include <QPainter>
#include <algorithm>

#include "models/dive_data.hpp"
#include "models/text_format.hpp"
#include "views/plan_palette.hpp"

namespace divenav::ui {

namespace {

QString text(const std::string& s) {
  return QString::fromStdString(s);
}

// The legend's entries: an icon kind and a label.
struct LegendEntry {
  QString label;
  int kind;  // 0 line in a colour, 1 dashed truth, 2 ellipse, 3 fix
  QColor colour;
};

std::vector<LegendEntry> legend_entries(const DiveData& data, const PlanStyle& style) {
  std::vector<LegendEntry> entries;
  if (data.track.size()) {
    entries.push_back({data.kind == InputKind::dive_log ? QObject::tr("device's own route")
                                                        : QObject::tr("reconstructed track"),
                       0, kTrack});
  }
  if (data.truth) entries.push_back({QObject::tr("true track (simulator)"), 1, QColor(70, 70, 70)});
  if (data.track.size() && data.track.cov_en_m2.front().allFinite()) {
    entries.push_back(
        {QObject::tr("95% ellipse every %1").arg(text(format_clock(style.ellipse_spacing_s))), 2,
         QColor(60, 110, 170)});
  }
  if (data.log && !data.log->fixes.empty() && data.track.origin) {
    entries.push_back({QObject::tr("surface GPS fix"), 3, QColor(255, 214, 0)});
  }
  if (style.plan) {
    entries.push_back({QObject::tr("plan, 95% ellipse at each turn"), 4, kPlanned});
    if (style.plan->over_dive)
      entries.push_back({QObject::tr("drift at the planned turn time"), 5, kDrift});
  }
  return entries;
}

constexpr double kLegendIcon_px = 24.0;
constexpr double kLegendGap_px = 14.0;
constexpr double kLegendRowGap_px = 3.0;
constexpr double kLegendPadding_px = 4.0;

QFont legend_font(const QFont& base) {
  return QFont(base.family(), 8);
}

// Where each entry goes when they flow left to right in rows across `width`.
std::vector<QRectF> flow_legend(const std::vector<LegendEntry>& entries, const QFont& font,
                                const QRectF& strip) {
  const QFontMetricsF m(font);
  std::vector<QRectF> out;
  double x = strip.left() + kLegendPadding_px;
  double y = strip.top() + kLegendPadding_px;
  for (const LegendEntry& e : entries) {
    const double width = kLegendIcon_px + 4 + m.horizontalAdvance(e.label);
    if (x > strip.left() + kLegendPadding_px && x + width > strip.right() - kLegendPadding_px) {
      x = strip.left() + kLegendPadding_px;
      y += m.height() + kLegendRowGap_px;
    }
    out.emplace_back(x, y, width, m.height());
    x += width + kLegendGap_px;
  }
  return out;
}

}  // namespace

void paint_plan_legend(QPainter& p, const PlanLayout& layout, const DiveData& data,
                       const PlanStyle& style, std::vector<QRectF>& texts) {
  const QRectF& strip = layout.legend;
  p.fillRect(strip, QColor(255, 255, 255));
  const std::vector<LegendEntry> entries = legend_entries(data, style);
  const QFont font = legend_font(p.font());
  const std::vector<QRectF> boxes = flow_legend(entries, font, strip);
  p.setFont(font);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const LegendEntry& e = entries[k];
    const QRectF& box = boxes[k];
    const QPointF icon(box.left() + 2, box.center().y());
    switch (e.kind) {
      case 0:
        p.setPen(QPen(e.colour, 2.5));
        p.drawLine(icon, icon + QPointF(20, 0));
        break;
      case 1:
        p.setPen(QPen(e.colour, 1.3, Qt::DashLine));
        p.drawLine(icon, icon + QPointF(20, 0));
        break;
      case 4:
        p.setPen(QPen(e.colour, 2.0, Qt::DashLine));
        p.drawLine(icon, icon + QPointF(20, 0));
        break;
      case 5:
        p.setPen(QPen(e.colour, 1.6));
        p.drawLine(icon, icon + QPointF(20, 0));
        break;
      case 2:
        p.setPen(QPen(e.colour, 1.0));
        p.setBrush(QColor(90, 150, 210, 40));
        p.drawEllipse(icon + QPointF(10, 0), 9.0, 5.0);
        p.setBrush(Qt::NoBrush);
        break;
      default:
        p.setPen(QPen(QColor(20, 20, 20), 1.0));
        p.setBrush(e.colour);
        p.drawPolygon(QPolygonF() << icon + QPointF(10, -5) << icon + QPointF(15, 4)
                                  << icon + QPointF(5, 4));
        p.setBrush(Qt::NoBrush);
    }
    p.setPen(kInk);
    const QRectF label(box.left() + kLegendIcon_px + 4, box.top(), box.width() - kLegendIcon_px - 4,
                       box.height());
    p.drawText(label, Qt::AlignLeft | Qt::AlignVCenter, e.label);
    texts.push_back(label);
  }
  p.setPen(QPen(kGrid, 1.0));
  if (layout.legend_beside) {
    p.drawLine(strip.topLeft(), strip.bottomLeft());
  } else {
    p.drawLine(strip.bottomLeft(), strip.bottomRight());
  }
}

PlanLayout plan_layout(const QRectF& rect, const DiveData& data, const PlanStyle& style,
                       const QFont& font) {
  PlanLayout layout;
  layout.map = rect;
  const std::vector<LegendEntry> entries = legend_entries(data, style);
  if ((data.track.size() == 0 && !style.plan) || entries.empty()) return layout;
  const QFont legend = legend_font(font);
  const QFontMetricsF metrics(legend);
  double widest = 0.0;
  for (const LegendEntry& e : entries) {
    widest = std::max(widest, kLegendIcon_px + 4 + metrics.horizontalAdvance(e.label));
  }
  const double column = widest + 2 * kLegendPadding_px;
  const double column_height =
      static_cast<double>(entries.size()) * (metrics.height() + kLegendRowGap_px) +
      2 * kLegendPadding_px;
  // A wide, short panel (the right-hand dock of a 1280x800 window) keeps its height for the map:
  // the legend goes beside it, one entry a row, when that leaves the map most of the width.
  if (rect.width() >= 1.5 * rect.height() && column <= 0.35 * rect.width() &&
      column_height <= rect.height()) {
    layout.legend_beside = true;
    layout.legend = QRectF(rect.right() - column, rect.top(), column, rect.height());
    layout.map = QRectF(rect.left(), rect.top(), rect.width() - column, rect.height());
    return layout;
  }
  const QRectF strip(rect.topLeft(), QSizeF(rect.width(), 1000.0));
  const std::vector<QRectF> boxes = flow_legend(entries, legend, strip);
  const double height = boxes.back().bottom() - rect.top() + kLegendPadding_px;
  layout.legend = QRectF(rect.topLeft(), QSizeF(rect.width(), height));
  layout.map = QRectF(rect.left(), rect.top() + height, rect.width(), rect.height() - height);
  return layout;
}

}  // namespace divenav::ui
