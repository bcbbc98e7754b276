#pragma once
// A scroll area that never shows a row cut in half: the visible part ends after the last row
// that fits (the rest of the height is left blank) and a scroll stops at the top of a row. A
// row is a band of the content's visible child widgets that overlap vertically (a form's label
// and its value are one row; a wrapped value makes its row taller). Used by the Summary panel,
// whose dock is shorter than its figures at 1280x800 (issue 12).
#include <QScrollArea>
#include <vector>

namespace divenav::ui {

class WholeRowScrollArea : public QScrollArea {
  Q_OBJECT
 public:
  struct Row {
    int top = 0;     // content pixels
    int bottom = 0;  // one past the last
  };

  explicit WholeRowScrollArea(QWidget* parent = nullptr);
  // Like setWidget (resizable), and follows the content's re-layouts.
  void set_content(QWidget* content);

  // The content's rows, top to bottom.
  [[nodiscard]] std::vector<Row> rows() const;

 protected:
  void resizeEvent(QResizeEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void snap_to_row_top(int value);
  void fit_whole_rows();

  bool snapping_ = false;
};

}  // namespace divenav::ui
