#pragma once
// The Kalman comparison (the seed's Figures 11–12, interactive): heading over time from each
// orientation method (raw gyro integration, compass, complementary, the seed's linear Kalman
// filter, the EKF and the smoother), the ±σ band of one chosen method, and every method's
// residual against a reference: the simulator's truth when the dive is simulated, otherwise
// the smoother (the best estimate). A click on a legend entry hides or shows that curve.
#include <QWidget>

class QComboBox;
class QLabel;

namespace divenav::ui {

class ChartStack;
class CurveChartView;
class DiveDocument;
class TakeWhenShown;
class TimeCursor;

class HeadingComparisonView : public QWidget {
  Q_OBJECT
 public:
  HeadingComparisonView(DiveDocument* document, TimeCursor* cursor, QWidget* parent = nullptr);
  [[nodiscard]] CurveChartView* heading_chart() const { return headings_; }
  [[nodiscard]] CurveChartView* residual_chart() const { return residuals_; }
  [[nodiscard]] QString note() const;
  [[nodiscard]] QComboBox* band_choice() const { return band_box_; }

 private:
  void on_document_changed();

  TakeWhenShown* hand_over_;  // put off while behind another dock's tab
  void rebuild();

  DiveDocument* document_;
  QLabel* note_;
  QComboBox* band_box_;
  CurveChartView* headings_;
  CurveChartView* residuals_;
  ChartStack* stack_;
};

}  // namespace divenav::ui
