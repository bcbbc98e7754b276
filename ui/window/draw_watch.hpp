#pragma once
// Knows when every shown view has drawn since a reset: each widget's next paint (for the 3-D
// view, its next frame on screen) ticks it off. `divenav --screenshot` waits for this before it
// saves the window, and so do the window tests.
#include <QObject>
#include <QPointer>
#include <QSet>
#include <QStringList>
#include <QWidget>
#include <vector>

namespace divenav::ui {

class DrawWatch : public QObject {
  Q_OBJECT
 public:
  // `widgets`: the views; a hidden one (e.g. a dock tab behind another) is not waited for.
  explicit DrawWatch(std::vector<QWidget*> widgets, QObject* parent = nullptr);

  // From now on, wait for a fresh paint of every visible view (and ask each for one).
  void reset();
  [[nodiscard]] bool all_drawn() const;
  // Object names of the views still waited for (for messages).
  [[nodiscard]] QStringList pending_names() const;

 signals:
  void drawn();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void tick(QWidget* widget);

  std::vector<QPointer<QWidget>> widgets_;
  QSet<QWidget*> pending_;
  bool armed_ = false;
};

}  // namespace divenav::ui
