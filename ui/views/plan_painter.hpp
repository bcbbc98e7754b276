#pragma once
// The plan view's picture, independent of any widget (the window and `divenav render` paint the
// same thing): north up, the track, 95% error ellipses along it at a chosen spacing, surface GPS
// fixes, entry and exit, the cursor with its heading and ellipse, a metres or latitude/longitude
// grid, a scale bar and a north arrow. The legend has its own strip above the map (it never
// covers the track) and every label is placed where it covers no other (label_placer.hpp).
#include <Eigen/Core>
#include <QFont>
#include <QPointF>
#include <QRectF>
#include <memory>
#include <optional>
#include <vector>

#include "models/plan_evaluation.hpp"

class QPainter;

namespace divenav::ui {

struct DiveData;
struct PlanExtent;

struct PlanStyle {
  double ellipse_spacing_s = 60.0;  // one 95% ellipse every this many seconds of the dive
  bool lat_lon_grid = false;        // otherwise metres from the entry point
  // The plan being edited (planning mode), drawn over the dive or alone; null: none.
  std::shared_ptr<const PlanOverlay> plan;
};

// Which part of the world the picture shows: a centre (east, north m) and a scale.
struct PlanFrame {
  QRectF rect;  // where to paint (pixels)
  Eigen::Vector2d centre_en_m = Eigen::Vector2d::Zero();
  double metres_per_px = 1.0;

  [[nodiscard]] QPointF to_screen(const Eigen::Vector2d& en_m) const;
  [[nodiscard]] Eigen::Vector2d to_world(const QPointF& px) const;
};

// The picture's parts: the legend strip along the top and the map below it.
struct PlanLayout {
  QRectF legend;
  QRectF map;
  bool legend_beside =
      false;  // a column right of the map (a wide, short panel), else a strip above
};
[[nodiscard]] PlanLayout plan_layout(const QRectF& rect, const DiveData& data,
                                     const PlanStyle& style, const QFont& font);

// The track's extent grown to hold the planned route and its ellipses (only the plan's when
// there is no track).
[[nodiscard]] PlanExtent extent_with_plan(const PlanExtent& track_extent, bool has_track,
                                          const PlanOverlay& plan);

// A frame that shows the whole track and its largest ellipse in `map`, with a few pixels of
// margin.
[[nodiscard]] PlanFrame fit_plan_frame(const PlanExtent& extent, const QRectF& map);

// Paints the legend in `layout.legend` and the map through `frame` (its rect: the map area).
// Returns the box of every text drawn (none overlap), for tests.
std::vector<QRectF> paint_plan(QPainter& painter, const PlanLayout& layout, const PlanFrame& frame,
                               const DiveData& data, const PlanStyle& style, double cursor_t_s);

// The sample drawn nearest to a pixel, within `radius_px`.
[[nodiscard]] std::optional<std::size_t> nearest_plan_sample(const DiveData& data,
                                                             const PlanFrame& frame,
                                                             const QPointF& px, double radius_px);

}  // namespace divenav::ui
