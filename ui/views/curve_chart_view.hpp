#pragma once
// A time chart of a few curves (with optional bands, e.g. ±σ), thinned to the pixel width for
// the visible span; the y range follows what is visible. The heading comparison and the signals
// view are made of these.
#include <QColor>
#include <QString>
#include <memory>
#include <vector>

#include "views/time_chart_view.hpp"

class QAreaSeries;
class QLineSeries;

namespace divenav::ui {

struct Curve {
  QString name;
  QColor colour;
  Qt::PenStyle style = Qt::SolidLine;
  double width = 1.5;
  // Shared, not copied: a 2-hour log has 720,000 samples per curve.
  std::shared_ptr<const std::vector<double>> t_s;
  std::shared_ptr<const std::vector<double>> values;
  // Null, or a ±band_sigma band drawn translucent behind the curve: around the curve itself, or
  // around zero (e.g. the σ a method claims, behind its residuals).
  std::shared_ptr<const std::vector<double>> band_sigma;
  bool band_around_zero = false;
  QString band_name;
};

class CurveChartView : public TimeChartView {
  Q_OBJECT
 public:
  CurveChartView(TimeCursor* cursor, QWidget* parent = nullptr);

  void set_curves(std::vector<Curve> curves, const QString& y_title, double start_s, double end_s);
  // No curves, and a message saying why.
  void clear_curves(const QString& reason);
  [[nodiscard]] std::size_t curve_count() const { return curves_.size(); }
  // A fixed y range instead of following the data (e.g. residuals around zero).
  void set_fixed_y_range(double low, double high);
  // Follow the 1st–99th percentile of the visible values instead of their extremes, so that a
  // filter's start-up transient does not squash the rest of the curves (they are clipped).
  void set_robust_y_range(bool robust) { robust_y_ = robust; }

 private:
  void refill(double from_s, double to_s);
  void remove_series();
  void make_legend_toggle();

  std::vector<Curve> curves_;
  std::vector<QLineSeries*> lines_;
  std::vector<QAreaSeries*> bands_;
  class QValueAxis* y_axis_;
  bool fixed_y_ = false;
  bool robust_y_ = false;
  bool refilling_ = false;
};

}  // namespace divenav::ui
