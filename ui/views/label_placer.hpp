#pragma once
// Places text in a picture so that no two labels cover each other: each label is offered at a
// few candidate boxes (in order of preference) and takes the first free one, or is left out when
// none is free (a grid label is not worth covering another). Also avoids marks that are not text
// (a track's points, a scale bar). The boxes placed are kept, so a test can check that nothing
// overlaps.
#include <QPointF>
#include <QRectF>
#include <optional>
#include <vector>

namespace divenav::ui {

class LabelPlacer {
 public:
  explicit LabelPlacer(const QRectF& bounds) : bounds_(bounds) {}

  // A box that must stay clear (legend, scale bar, north arrow), counted as placed text.
  void reserve(const QRectF& box);
  // Points other labels should avoid when they can (e.g. the track on screen).
  void avoid_points(std::vector<QPointF> points);

  // The first candidate inside the bounds that covers no placed box (and, among those, covers
  // the fewest avoided points); nullopt when every candidate overlaps.
  [[nodiscard]] std::optional<QRectF> place(const std::vector<QRectF>& candidates);
  [[nodiscard]] const std::vector<QRectF>& placed() const { return placed_; }

 private:
  [[nodiscard]] bool free(const QRectF& box) const;
  [[nodiscard]] int points_under(const QRectF& box) const;

  QRectF bounds_;
  std::vector<QRectF> placed_;
  std::vector<QPointF> avoided_;
};

// True when any two of `boxes` intersect (by more than `slack_px` on both axes).
[[nodiscard]] bool any_overlap(const std::vector<QRectF>& boxes, double slack_px = 0.5);

}  // namespace divenav::ui
