#pragma once
// Charts of the same dive one above the other while each gets a readable height, and one at a
// time (picked in a "Show" box) when they do not: three charts in a 250-pixel dock are each too
// short for their axis labels and titles (Qt Charts then elides them to "..."). The charts keep
// their links (shared time span, cursor) whichever is shown.
#include <QStringList>
#include <QWidget>
#include <vector>

class QComboBox;
class QLabel;
class QSplitter;

namespace divenav::ui {

class ChartStack : public QWidget {
  Q_OBJECT
 public:
  // Below this height per chart, one chart at a time.
  static constexpr int kMinChartHeight_px = 200;

  explicit ChartStack(QWidget* parent = nullptr);

  // `chart` under `name` (what the Show box calls it), with a share of the height when stacked.
  void add_chart(QWidget* chart, const QString& name, int stretch = 1);
  // Whether a chart has something to show (a chart without is neither stacked nor offered).
  void set_available(QWidget* chart, bool available);
  // The Show box (and its label), for the owner to place in its own row of controls.
  [[nodiscard]] QWidget* chooser() const { return chooser_; }
  [[nodiscard]] bool stacked() const { return stacked_; }

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void arrange();
  [[nodiscard]] std::vector<int> available_indices() const;

  QSplitter* splitter_;
  QWidget* chooser_;
  QComboBox* choice_;
  std::vector<QWidget*> charts_;
  std::vector<bool> available_;
  std::vector<int> stretch_;
  QStringList names_;
  bool stacked_ = true;
};

}  // namespace divenav::ui
