#include "views/plan_painter.hpp"

#include <QObject>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geo/georeference.hpp"
#include "models/colour_scheme.hpp"
#include "models/dive_data.hpp"
#include "models/prepared_views.hpp"
#include "models/series_sampling.hpp"
#include "models/text_format.hpp"
#include "views/label_placer.hpp"
#include "views/plan_legend.hpp"
#include "views/plan_palette.hpp"

namespace divenav::ui {

namespace {

QColor qt_colour(Rgb c, int alpha = 255) {
  return QColor(c.r, c.g, c.b, alpha);
}

QString text(const std::string& s) {
  return QString::fromStdString(s);
}

Eigen::Vector2d en_of(const Track& track, std::size_t i) {
  return track.position_enu_m[i].head<2>();
}

// A label to place: its text, font and candidate boxes, most preferred first.
struct PendingLabel {
  QString text;
  QFont font;
  QColor colour;
  std::vector<QRectF> candidates;
};

QFont small_font(const QPainter& p, int size_pt, QFont::Weight weight = QFont::Normal) {
  return QFont(p.font().family(), size_pt, weight);
}

QRectF text_box(const QFont& font, const QString& label) {
  const QFontMetricsF m(font);
  return QRectF(0, 0, m.horizontalAdvance(label) + 4, m.height());
}

// East labels sit along the bottom edge, north labels along the left edge.
void paint_metre_grid(QPainter& p, const PlanFrame& f, std::vector<PendingLabel>& labels) {
  const double width_m = f.rect.width() * f.metres_per_px;
  const double step = nice_step(width_m / 5.0);
  const Eigen::Vector2d low = f.to_world(f.rect.bottomLeft());
  const Eigen::Vector2d high = f.to_world(f.rect.topRight());
  const QFont font = small_font(p, 8);
  const int decimals = step < 1 ? 1 : 0;
  for (double e = std::ceil(low.x() / step) * step; e <= high.x(); e += step) {
    const double x = f.to_screen({e, 0.0}).x();
    p.setPen(QPen(kGrid, std::fabs(e) < 1e-9 ? 1.6 : 0.8));
    p.drawLine(QPointF(x, f.rect.top()), QPointF(x, f.rect.bottom()));
    const QString label = text(format_number(e, decimals) + " m E");
    const QRectF box = text_box(font, label);
    labels.push_back(
        {label, font, kGridLabel, {box.translated(x + 2, f.rect.bottom() - box.height() - 2)}});
  }
  for (double n = std::ceil(low.y() / step) * step; n <= high.y(); n += step) {
    const double y = f.to_screen({0.0, n}).y();
    p.setPen(QPen(kGrid, std::fabs(n) < 1e-9 ? 1.6 : 0.8));
    p.drawLine(QPointF(f.rect.left(), y), QPointF(f.rect.right(), y));
    const QString label = text(format_number(n, decimals) + " m N");
    const QRectF box = text_box(font, label);
    labels.push_back(
        {label, font, kGridLabel, {box.translated(f.rect.left() + 2, y - box.height() - 1)}});
  }
}

void paint_lat_lon_grid(QPainter& p, const PlanFrame& f, const LatLon& origin,
                        std::vector<PendingLabel>& labels) {
  const Georeference geo(origin.lat_deg, origin.lon_deg);
  const Eigen::Vector2d low = f.to_world(f.rect.bottomLeft());
  const Eigen::Vector2d high = f.to_world(f.rect.topRight());
  const LatLon south_west = geo.to_lat_lon(low.x(), low.y());
  const LatLon north_east = geo.to_lat_lon(high.x(), high.y());
  const double lat_step = nice_step((north_east.lat_deg - south_west.lat_deg) / 4.0);
  const double lon_step = nice_step((north_east.lon_deg - south_west.lon_deg) / 4.0);
  const int decimals =
      static_cast<int>(std::clamp(std::ceil(-std::log10(std::min(lat_step, lon_step))), 0.0, 8.0));
  const QFont font = small_font(p, 8);
  constexpr int kSamples = 24;  // lines of constant latitude/longitude are drawn as polylines
  for (double lat = std::ceil(south_west.lat_deg / lat_step) * lat_step; lat <= north_east.lat_deg;
       lat += lat_step) {
    QPolygonF line;
    for (int k = 0; k <= kSamples; ++k) {
      const double lon =
          south_west.lon_deg + (north_east.lon_deg - south_west.lon_deg) * k / kSamples;
      line << f.to_screen(geo.to_enu_m(lat, lon).head<2>());
    }
    p.setPen(QPen(kGrid, 0.8));
    p.drawPolyline(line);
    const QString label =
        QString("%1° %2").arg(std::fabs(lat), 0, 'f', decimals).arg(lat >= 0 ? 'N' : 'S');
    const QRectF box = text_box(font, label);
    labels.push_back({label,
                      font,
                      kGridLabel,
                      {box.translated(f.rect.left() + 2, line.first().y() - box.height() - 1)}});
  }
  for (double lon = std::ceil(south_west.lon_deg / lon_step) * lon_step; lon <= north_east.lon_deg;
       lon += lon_step) {
    QPolygonF line;
    for (int k = 0; k <= kSamples; ++k) {
      const double lat =
          south_west.lat_deg + (north_east.lat_deg - south_west.lat_deg) * k / kSamples;
      line << f.to_screen(geo.to_enu_m(lat, lon).head<2>());
    }
    p.setPen(QPen(kGrid, 0.8));
    p.drawPolyline(line);
    const QString label =
        QString("%1° %2").arg(std::fabs(lon), 0, 'f', decimals).arg(lon >= 0 ? 'E' : 'W');
    const QRectF box = text_box(font, label);
    labels.push_back({label,
                      font,
                      kGridLabel,
                      {box.translated(line.first().x() + 2, f.rect.bottom() - box.height() - 2)}});
  }
}

void paint_ellipse(QPainter& p, const PlanFrame& f, const Eigen::Vector2d& centre,
                   const Eigen::Matrix2d& cov) {
  if (!cov.allFinite()) return;  // a device's own route carries no uncertainty
  const ErrorEllipse e = ellipse_95(cov);
  p.save();
  p.translate(f.to_screen(centre));
  p.rotate(e.major_axis_heading_deg);  // clockwise from north (screen up) in a y-down frame
  const double minor_px = e.semi_minor_m / f.metres_per_px;
  const double major_px = e.semi_major_m / f.metres_per_px;
  p.drawEllipse(QPointF(0, 0), minor_px, major_px);
  p.restore();
}

void paint_ellipses(QPainter& p, const PlanFrame& f, const Track& track, double spacing_s) {
  if (!(spacing_s > 0.0) || track.size() == 0) return;
  p.setPen(QPen(QColor(60, 110, 170, 150), 1.0));
  p.setBrush(QColor(90, 150, 210, 28));
  for (double t = track.t_s.front(); t <= track.t_s.back() + 1e-9; t += spacing_s) {
    const std::size_t i = nearest_index(track.t_s, t);
    paint_ellipse(p, f, en_of(track, i), track.cov_en_m2[i]);
  }
  p.setBrush(Qt::NoBrush);
}

// A track as one polyline thinned to what the pixels can show (a point closer than
// `min_gap_px` to the last one drawn adds nothing), the last sample always kept. Returns it.
QPolygonF paint_path(QPainter& p, const PlanFrame& f, const Track& track, const QPen& pen,
                     double min_gap_px) {
  QPolygonF line;
  if (track.size() < 2) return line;
  QPointF last(std::numeric_limits<double>::infinity(), 0.0);
  for (std::size_t i = 0; i < track.size(); ++i) {
    const QPointF point = f.to_screen(en_of(track, i));
    const QPointF gap = point - last;
    if (gap.x() * gap.x() + gap.y() * gap.y() < min_gap_px * min_gap_px && i + 1 < track.size()) {
      continue;
    }
    line << point;
    last = point;
  }
  p.setPen(pen);
  p.drawPolyline(line);
  return line;
}

// Boxes of `size` around a mark at `at`, `gap_px` away: right, left, above, below, then the
// diagonals.
std::vector<QRectF> around(const QPointF& at, const QSizeF& size, double gap_px) {
  const double w = size.width();
  const double h = size.height();
  const std::vector<QPointF> corners = {
      {at.x() + gap_px, at.y() - h / 2},          {at.x() - gap_px - w, at.y() - h / 2},
      {at.x() - w / 2, at.y() - gap_px - h},      {at.x() - w / 2, at.y() + gap_px},
      {at.x() + gap_px, at.y() - gap_px - h},     {at.x() + gap_px, at.y() + gap_px},
      {at.x() - gap_px - w, at.y() - gap_px - h}, {at.x() - gap_px - w, at.y() + gap_px}};
  std::vector<QRectF> out;
  for (const QPointF& corner : corners) out.emplace_back(corner, size);
  return out;
}

void paint_marker(QPainter& p, const QPointF& at, Rgb colour, const QString& label,
                  std::vector<PendingLabel>& labels) {
  p.setPen(QPen(Qt::white, 1.5));
  p.setBrush(qt_colour(colour));
  p.drawEllipse(at, 6.0, 6.0);
  p.setBrush(Qt::NoBrush);
  const QFont font = small_font(p, 9, QFont::Bold);
  labels.push_back({label, font, qt_colour(colour), around(at, text_box(font, label).size(), 9)});
}

// The planned legs (dashed), each turn point's 95 % ellipse and number, and over a dive the
// drift from each planned turn point to where the reconstruction was at the planned time.
void paint_planned_route(QPainter& p, const PlanFrame& f, const PlanOverlay& plan,
                         std::vector<PendingLabel>& labels) {
  p.setPen(QPen(QColor(kPlanned.red(), kPlanned.green(), kPlanned.blue(), 170), 1.2));
  p.setBrush(QColor(kPlanned.red(), kPlanned.green(), kPlanned.blue(), 30));
  for (const PlanOverlayLeg& leg : plan.legs)
    paint_ellipse(p, f, leg.ellipse_centre_en_m, leg.ellipse_cov_m2);
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(kPlanned, 2.0, Qt::DashLine, Qt::RoundCap, Qt::RoundJoin));
  for (const PlanOverlayLeg& leg : plan.legs)
    p.drawLine(f.to_screen(leg.start_en_m), f.to_screen(leg.end_en_m));
  const QFont font = small_font(p, 8, QFont::Bold);
  for (std::size_t k = 0; k < plan.legs.size(); ++k) {
    const PlanOverlayLeg& leg = plan.legs[k];
    const QPointF end = f.to_screen(leg.end_en_m);
    if (leg.reconstructed_end_en_m) {
      const QPointF reached = f.to_screen(*leg.reconstructed_end_en_m);
      p.setPen(QPen(kDrift, 1.6));
      p.drawLine(end, reached);
      p.setBrush(kDrift);
      p.drawEllipse(reached, 3.0, 3.0);
      p.setBrush(Qt::NoBrush);
    }
    p.setPen(QPen(Qt::white, 1.2));
    p.setBrush(kPlanned);
    p.drawRect(QRectF(end - QPointF(4, 4), QSizeF(8, 8)));
    p.setBrush(Qt::NoBrush);
    const QString label = QString::number(k + 1);
    labels.push_back({label, font, kPlanned, around(end, text_box(font, label).size(), 7)});
  }
}

void paint_fixes(QPainter& p, const PlanFrame& f, const DiveData& data,
                 std::vector<PendingLabel>& labels) {
  if (!data.log || !data.track.origin) return;
  const Georeference geo(data.track.origin->lat_deg, data.track.origin->lon_deg);
  const QFont font = small_font(p, 8);
  for (const SurfaceFix& fix : data.log->fixes) {
    const QPointF at = f.to_screen(geo.to_enu_m(fix.lat_deg, fix.lon_deg).head<2>());
    QPolygonF triangle;
    triangle << at + QPointF(0, -9) << at + QPointF(8, 6) << at + QPointF(-8, 6);
    p.setPen(QPen(QColor(20, 20, 20), 1.2));
    p.setBrush(QColor(255, 214, 0));
    p.drawPolygon(triangle);
    p.setBrush(Qt::NoBrush);
    const QString label = QString("GPS fix ±%1 m").arg(fix.sigma_m, 0, 'f', 0);
    labels.push_back(
        {label, font, QColor(20, 20, 20), around(at, text_box(font, label).size(), 11)});
  }
}

void paint_cursor(QPainter& p, const PlanFrame& f, const Track& track, double cursor_t_s) {
  const std::size_t i = nearest_index(track.t_s, cursor_t_s);
  const Rgb c = cursor_colour();
  p.setPen(QPen(qt_colour(c), 2.0));
  p.setBrush(qt_colour(c, 40));
  paint_ellipse(p, f, en_of(track, i), track.cov_en_m2[i]);
  const QPointF at = f.to_screen(en_of(track, i));
  const double heading_rad = track.heading_deg[i] * M_PI / 180.0;
  if (std::isfinite(heading_rad)) {
    const QPointF tip = at + 22.0 * QPointF(std::sin(heading_rad), -std::cos(heading_rad));
    p.drawLine(at, tip);
    const QPointF back = (at - tip) / 22.0 * 8.0;
    const QPointF side(-back.y() * 0.5, back.x() * 0.5);
    p.setBrush(qt_colour(c));
    p.drawPolygon(QPolygonF() << tip << tip + back + side << tip + back - side);
  }
  p.setPen(QPen(Qt::white, 1.5));
  p.setBrush(qt_colour(c));
  p.drawEllipse(at, 5.0, 5.0);
  p.setBrush(Qt::NoBrush);
}

// Bottom left; returns the box it takes.
QRectF paint_scale_bar(QPainter& p, const PlanFrame& f, std::vector<QRectF>& texts) {
  const double length_m = nice_step(f.rect.width() * f.metres_per_px / 5.0);
  const double length_px = length_m / f.metres_per_px;
  const QPointF start = f.rect.bottomLeft() + QPointF(14, -12);
  const QFont font = small_font(p, 9);
  const double text_height = QFontMetricsF(font).height();
  const QRectF box(start + QPointF(-6, -text_height - 8), QSizeF(length_px + 12, text_height + 14));
  p.fillRect(box, QColor(255, 255, 255, 215));
  p.setPen(QPen(kInk, 2.0));
  p.drawLine(start, start + QPointF(length_px, 0));
  p.drawLine(start + QPointF(0, -5), start + QPointF(0, 4));
  p.drawLine(start + QPointF(length_px, -5), start + QPointF(length_px, 4));
  p.setFont(font);
  const QRectF label(start + QPointF(0, -text_height - 5), QSizeF(length_px, text_height));
  p.drawText(label, Qt::AlignCenter, text(format_number(length_m, length_m < 1 ? 1 : 0) + " m"));
  texts.push_back(label);
  return box;
}

// Top right; returns the box it takes.
QRectF paint_north_arrow(QPainter& p, const PlanFrame& f, std::vector<QRectF>& texts) {
  const QPointF base = f.rect.topRight() + QPointF(-22, 44);
  p.setPen(QPen(kInk, 1.2));
  p.setBrush(kInk);
  p.drawPolygon(QPolygonF() << base + QPointF(0, -26) << base + QPointF(7, 0)
                            << base + QPointF(0, -6) << base + QPointF(-7, 0));
  p.setBrush(Qt::NoBrush);
  p.setFont(small_font(p, 10, QFont::Bold));
  const QRectF label(base + QPointF(-10, -42), QSizeF(20, 15));
  p.drawText(label, Qt::AlignCenter, "N");
  texts.push_back(label);
  return QRectF(base + QPointF(-12, -44), QSizeF(24, 48));
}

// Draws each pending label at the first free candidate (left out when none is free).
void place_labels(QPainter& p, LabelPlacer& placer, const std::vector<PendingLabel>& labels) {
  for (const PendingLabel& label : labels) {
    const std::optional<QRectF> box = placer.place(label.candidates);
    if (!box) continue;
    p.setFont(label.font);
    p.setPen(label.colour);
    p.drawText(*box, Qt::AlignCenter, label.text);
  }
}

}  // namespace

QPointF PlanFrame::to_screen(const Eigen::Vector2d& en_m) const {
  const QPointF middle = rect.center();
  return {middle.x() + (en_m.x() - centre_en_m.x()) / metres_per_px,
          middle.y() - (en_m.y() - centre_en_m.y()) / metres_per_px};
}

Eigen::Vector2d PlanFrame::to_world(const QPointF& px) const {
  const QPointF middle = rect.center();
  return {centre_en_m.x() + (px.x() - middle.x()) * metres_per_px,
          centre_en_m.y() - (px.y() - middle.y()) * metres_per_px};
}

PlanExtent extent_with_plan(const PlanExtent& track_extent, bool has_track,
                            const PlanOverlay& plan) {
  PlanExtent out = track_extent;
  bool first = !has_track;
  for (const PlanOverlayLeg& leg : plan.legs) {
    for (const Eigen::Vector2d& at : {leg.start_en_m, leg.end_en_m}) {
      out.low_en_m = first ? at : Eigen::Vector2d(out.low_en_m.cwiseMin(at));
      out.high_en_m = first ? at : Eigen::Vector2d(out.high_en_m.cwiseMax(at));
      first = false;
    }
    // The plan's ellipses are what the planning mode is about: all of each is kept in the fit.
    if (leg.ellipse_cov_m2.allFinite()) {
      const double r = ellipse_95(leg.ellipse_cov_m2).semi_major_m;
      out.low_en_m = out.low_en_m.cwiseMin(leg.ellipse_centre_en_m - Eigen::Vector2d::Constant(r));
      out.high_en_m =
          out.high_en_m.cwiseMax(leg.ellipse_centre_en_m + Eigen::Vector2d::Constant(r));
    }
  }
  return out;
}

PlanFrame fit_plan_frame(const PlanExtent& extent, const QRectF& map) {
  PlanFrame frame;
  frame.rect = map;
  if (map.width() < 2 || map.height() < 2) return frame;
  // The ellipses far from a fix can be much larger than the track: the fit is for the track, with
  // room for its ellipses up to a tenth of its size on each side (a zoom out shows the rest), so
  // that the track fills the panel one way or the other.
  const double track_span_m = (extent.high_en_m - extent.low_en_m).maxCoeff();
  const Eigen::Vector2d margin =
      Eigen::Vector2d::Constant(std::min(extent.largest_ellipse_m, 0.1 * track_span_m));
  const Eigen::Vector2d low = extent.low_en_m - margin;
  const Eigen::Vector2d high = extent.high_en_m + margin;
  const Eigen::Vector2d span = (high - low).cwiseMax(Eigen::Vector2d::Constant(1.0));
  frame.centre_en_m = (low + high) / 2.0;
  // A few pixels clear of the edges: room for the entry and exit marks.
  constexpr double kEdge_px = 14.0;
  frame.metres_per_px = std::max(span.x() / std::max(map.width() - 2 * kEdge_px, 1.0),
                                 span.y() / std::max(map.height() - 2 * kEdge_px, 1.0));
  return frame;
}

std::vector<QRectF> paint_plan(QPainter& p, const PlanLayout& layout, const PlanFrame& f,
                               const DiveData& data, const PlanStyle& style, double cursor_t_s) {
  std::vector<QRectF> texts;
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  const Track& track = data.track;
  if (track.size() == 0 && !style.plan) {
    p.fillRect(layout.legend.united(f.rect), QColor(246, 250, 253));
    p.setPen(kInk);
    p.drawText(f.rect, Qt::AlignCenter, QObject::tr("No dive loaded."));
    p.restore();
    return texts;
  }
  paint_plan_legend(p, layout, data, style, texts);
  p.setClipRect(f.rect);
  p.fillRect(f.rect, QColor(246, 250, 253));
  std::vector<PendingLabel> grid_labels;
  const bool lat_lon = style.lat_lon_grid && track.origin.has_value();
  if (lat_lon) {
    paint_lat_lon_grid(p, f, *track.origin, grid_labels);
  } else {
    paint_metre_grid(p, f, grid_labels);
  }
  paint_ellipses(p, f, track, style.ellipse_spacing_s);
  // One colour for the track: motion modes alternate every few seconds, far below a pixel at
  // this scale, and blended colours would read as a mode of their own (the 3-D view and the
  // depth profile show the modes).
  QPolygonF drawn;
  if (data.truth) {
    drawn = paint_path(p, f, *data.truth, QPen(QColor(70, 70, 70, 200), 1.3, Qt::DashLine), 1.0);
  }
  drawn << paint_path(p, f, track, QPen(kTrack, 2.2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin),
                      0.5);
  std::vector<PendingLabel> mark_labels;
  if (style.plan) paint_planned_route(p, f, *style.plan, mark_labels);
  if (track.size()) {
    paint_fixes(p, f, data, mark_labels);
    paint_marker(p, f.to_screen(en_of(track, 0)), entry_colour(), QObject::tr("Entry"),
                 mark_labels);
    paint_marker(p, f.to_screen(en_of(track, track.size() - 1)), exit_colour(), QObject::tr("Exit"),
                 mark_labels);
    paint_cursor(p, f, track, cursor_t_s);
  }

  LabelPlacer placer(f.rect);
  placer.reserve(paint_scale_bar(p, f, texts));
  placer.reserve(paint_north_arrow(p, f, texts));
  if (style.lat_lon_grid && !track.origin && track.size()) {
    p.setPen(QColor(160, 40, 30));
    p.setFont(small_font(p, 9));
    const QRectF area = f.rect.adjusted(8, 8, -40, -44);
    const QRectF box = p.boundingRect(area, Qt::AlignBottom | Qt::AlignRight | Qt::TextWordWrap,
                                      QObject::tr("No GPS fix in this log: latitude/longitude "
                                                  "unknown, grid in metres from the entry point."));
    p.drawText(box, Qt::AlignBottom | Qt::AlignRight | Qt::TextWordWrap,
               QObject::tr("No GPS fix in this log: latitude/longitude unknown, grid in metres "
                           "from the entry point."));
    placer.reserve(box);
    texts.push_back(box);
  }
  const std::size_t reserved = placer.placed().size();
  // Marks' labels first (they must show), keeping off the track; grid labels where room is left.
  placer.avoid_points(std::vector<QPointF>(drawn.begin(), drawn.end()));
  place_labels(p, placer, mark_labels);
  placer.avoid_points({});
  place_labels(p, placer, grid_labels);
  for (std::size_t k = reserved; k < placer.placed().size(); ++k) {
    texts.push_back(placer.placed()[k]);
  }
  p.restore();
  return texts;
}

std::optional<std::size_t> nearest_plan_sample(const DiveData& data, const PlanFrame& frame,
                                               const QPointF& px, double radius_px) {
  std::optional<std::size_t> best;
  double best_sq = radius_px * radius_px;
  const Track& track = data.track;
  for (std::size_t i = 0; i < track.size(); ++i) {
    const QPointF gap = frame.to_screen(en_of(track, i)) - px;
    const double distance_sq = gap.x() * gap.x() + gap.y() * gap.y();
    if (distance_sq < best_sq) {
      best_sq = distance_sq;
      best = i;
    }
  }
  return best;
}

}  // namespace divenav::ui
