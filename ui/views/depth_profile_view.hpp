#pragma once
// Depth against time (Qt Charts), depth increasing downwards as on a dive computer, with the
// motion modes as coloured bands behind it, the water temperature on a second axis, and every
// ascent faster than 10 m/min drawn in red and listed.
#include <memory>
#include <vector>

#include "views/time_chart_view.hpp"

class QLineSeries;

namespace divenav::ui {

class DiveDocument;
struct DiveData;

class DepthProfileView : public TimeChartView {
  Q_OBJECT
 public:
  DepthProfileView(DiveDocument* document, TimeCursor* cursor, QWidget* parent = nullptr);

 protected:
  void paint_bands(QPainter* painter, const QRectF& plot_area) override;
  void paint_overlay(QPainter* painter, const QRectF& plot_area) override;

 private:
  void on_document_changed();
  void refill(double from_s, double to_s);
  // Depth and temperature ticks for the plot's height.
  void scale_value_axes();
  void paint_fast_ascents(QPainter* painter);

  DiveDocument* document_;
  QLineSeries* depth_ = nullptr;
  QLineSeries* temperature_ = nullptr;
  QLineSeries* fast_ascent_legend_ = nullptr;
  class QValueAxis* depth_axis_ = nullptr;
  class QValueAxis* temperature_axis_ = nullptr;
  double scaled_height_px_ = 0.0;  // the plot height the value axes were scaled for
};

}  // namespace divenav::ui
