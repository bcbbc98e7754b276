#include "views/label_placer.hpp"

#include <algorithm>
#include <limits>

namespace divenav::ui {

void LabelPlacer::reserve(const QRectF& box) {
  placed_.push_back(box);
}

void LabelPlacer::avoid_points(std::vector<QPointF> points) {
  avoided_ = std::move(points);
}

bool LabelPlacer::free(const QRectF& box) const {
  if (!bounds_.contains(box)) return false;
  return std::none_of(placed_.begin(), placed_.end(),
                      [&](const QRectF& other) { return other.intersects(box); });
}

int LabelPlacer::points_under(const QRectF& box) const {
  return static_cast<int>(std::count_if(avoided_.begin(), avoided_.end(),
                                        [&](const QPointF& p) { return box.contains(p); }));
}

std::optional<QRectF> LabelPlacer::place(const std::vector<QRectF>& candidates) {
  std::optional<QRectF> best;
  int fewest = std::numeric_limits<int>::max();
  for (const QRectF& box : candidates) {
    if (!free(box)) continue;
    const int covered = points_under(box);
    if (covered < fewest) {
      fewest = covered;
      best = box;
      if (covered == 0) break;
    }
  }
  if (best) placed_.push_back(*best);
  return best;
}

bool any_overlap(const std::vector<QRectF>& boxes, double slack_px) {
  for (std::size_t a = 0; a < boxes.size(); ++a) {
    for (std::size_t b = a + 1; b < boxes.size(); ++b) {
      const QRectF common = boxes[a].intersected(boxes[b]);
      if (common.width() > slack_px && common.height() > slack_px) return true;
    }
  }
  return false;
}

}  // namespace divenav::ui
