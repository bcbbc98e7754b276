#pragma once
// A view's hand-over of a new dive, put off while the view is out of sight in a shown window (a
// dock behind another's tab) until it is next shown. The heading comparison and signals views
// sit behind the depth profile's tab; building their Qt Charts series is most of the time the
// window takes the loaded dive on the GUI thread (docs/benchmarks-ui.md), and a picture nobody
// sees need not be drawn yet. A view alone (a test, a picture) or in sight takes it at once.
#include <QObject>
#include <functional>

class QWidget;

namespace divenav::ui {

class TakeWhenShown : public QObject {
  Q_OBJECT
 public:
  TakeWhenShown(QWidget* view, std::function<void()> take);

  // The document changed: take it now, or when the view is next shown.
  void request();
  [[nodiscard]] bool pending() const { return pending_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void follow_dock();
  void take_if_pending();

  QWidget* view_;
  QObject* followed_dock_ = nullptr;
  std::function<void()> take_;
  bool pending_ = false;
};

}  // namespace divenav::ui
