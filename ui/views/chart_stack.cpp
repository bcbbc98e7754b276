#include "views/chart_stack.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

namespace divenav::ui {

ChartStack::ChartStack(QWidget* parent)
    : QWidget(parent),
      splitter_(new QSplitter(Qt::Vertical, this)),
      chooser_(new QWidget(this)),
      choice_(new QComboBox(chooser_)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter_);
  auto* row = new QHBoxLayout(chooser_);
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(new QLabel(tr("Show:"), chooser_));
  row->addWidget(choice_);
  choice_->setObjectName("chart_choice");
  chooser_->hide();
  connect(choice_, &QComboBox::currentIndexChanged, this, &ChartStack::arrange);
}

void ChartStack::add_chart(QWidget* chart, const QString& name, int stretch) {
  splitter_->addWidget(chart);
  splitter_->setStretchFactor(static_cast<int>(charts_.size()), stretch);
  charts_.push_back(chart);
  available_.push_back(true);
  stretch_.push_back(stretch);
  names_.push_back(name);
  arrange();
}

void ChartStack::set_available(QWidget* chart, bool available) {
  for (std::size_t k = 0; k < charts_.size(); ++k) {
    if (charts_[k] == chart) available_[k] = available;
  }
  arrange();
}

std::vector<int> ChartStack::available_indices() const {
  std::vector<int> out;
  for (std::size_t k = 0; k < charts_.size(); ++k) {
    if (available_[k]) out.push_back(static_cast<int>(k));
  }
  return out;
}

void ChartStack::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  arrange();
}

void ChartStack::arrange() {
  const std::vector<int> shown = available_indices();
  const int count = static_cast<int>(shown.size());
  const bool was_stacked = stacked_;
  stacked_ = count <= 1 || height() >= count * kMinChartHeight_px;
  // The Show box lists the available charts; keep the one picked when the list is the same.
  QStringList names;
  for (const int k : shown) names.push_back(names_[k]);
  QStringList listed;
  for (int i = 0; i < choice_->count(); ++i) listed.push_back(choice_->itemText(i));
  const bool charts_changed = names != listed;
  if (charts_changed) {
    const QSignalBlocker block(choice_);
    const QString picked = choice_->currentText();
    choice_->clear();
    choice_->addItems(names);
    choice_->setCurrentIndex(std::max(0, static_cast<int>(names.indexOf(picked))));
  }
  chooser_->setVisible(!stacked_);
  // Stacked again, or other charts: each its share again (a splitter keeps the sizes it had
  // while some were hidden, which can leave one a few pixels tall).
  if (stacked_ && (!was_stacked || charts_changed)) {
    QList<int> sizes;
    for (std::size_t k = 0; k < charts_.size(); ++k)
      sizes.push_back(available_[k] ? stretch_[k] * 1000 : 0);
    splitter_->setSizes(sizes);
  }
  const int picked = choice_->currentIndex();
  for (std::size_t k = 0; k < charts_.size(); ++k) {
    const auto position = std::find(shown.begin(), shown.end(), static_cast<int>(k));
    const bool available = position != shown.end();
    charts_[k]->setVisible(available && (stacked_ || position - shown.begin() == picked));
  }
}

}  // namespace divenav::ui
