#include "models/dive_document.hpp"

#include "models/view_preparation.hpp"

namespace divenav::ui {

DiveDocument::DiveDocument(QObject* parent)
    : QObject(parent), data_(std::make_shared<const DiveData>()), views_(prepare_views(*data_)) {}

void DiveDocument::set_data(std::shared_ptr<const DiveData> data,
                            std::shared_ptr<const PreparedViews> views) {
  data_ = data ? std::move(data) : std::make_shared<const DiveData>();
  views_ = views ? std::move(views) : prepare_views(*data_);
  emit changed();
}

}  // namespace divenav::ui
