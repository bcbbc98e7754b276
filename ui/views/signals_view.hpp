#pragma once
// The sensor signals of the seed's §3 (Figures 4–7): the raw accelerometer axes, the same axes
// band-passed 0.5–4 Hz (gravity and noise removed: the fin kicks remain), and the magnitude of
// the specific force raw, band-passed and low-passed. Raw signals come from the log itself,
// the filtered ones from the signal layer; an input without its log says so.
#include <QWidget>

class QLabel;

namespace divenav::ui {

class ChartStack;
class CurveChartView;
class DiveDocument;
class TakeWhenShown;
class TimeCursor;

class SignalsView : public QWidget {
  Q_OBJECT
 public:
  SignalsView(DiveDocument* document, TimeCursor* cursor, QWidget* parent = nullptr);
  [[nodiscard]] CurveChartView* axes_chart() const { return axes_; }
  [[nodiscard]] CurveChartView* filtered_chart() const { return filtered_; }
  [[nodiscard]] CurveChartView* magnitude_chart() const { return magnitude_; }
  [[nodiscard]] QString note() const;

 private:
  void on_document_changed();

  TakeWhenShown* hand_over_;  // put off while behind another dock's tab

  DiveDocument* document_;
  QLabel* note_;
  CurveChartView* axes_;
  CurveChartView* filtered_;
  CurveChartView* magnitude_;
  ChartStack* stack_;
};

}  // namespace divenav::ui
