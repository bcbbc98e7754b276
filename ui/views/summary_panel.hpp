#pragma once
// The figures a diver asks first: duration, distance, maximum depth, kicks, final uncertainty,
// where the dive ended, what the pipeline estimated (stride, current) and every warning.
#include <QWidget>
#include <vector>

class QLabel;
class QFormLayout;
class QVBoxLayout;

namespace divenav::ui {

class DiveDocument;

class SummaryPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SummaryPanel(DiveDocument* document, QWidget* parent = nullptr);
  // "Label: value" lines as shown, for tests and the headless render.
  [[nodiscard]] QString text() const;
  // The labels shown (title, each row's label and value, the warnings), e.g. to check that none
  // covers another.
  [[nodiscard]] std::vector<QLabel*> labels() const;

 private:
  void on_document_changed();
  void show_notes(const QStringList& notes);

  DiveDocument* document_;
  QWidget* content_;
  QLabel* title_;
  QFormLayout* figures_;
  QVBoxLayout* notes_;  // one label per warning or note: each a whole row when scrolled
  std::vector<QLabel*> note_labels_;
};

}  // namespace divenav::ui
