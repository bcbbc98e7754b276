#pragma once
// The dive the window shows, with what its views draw prepared (prepared_views.hpp). Views
// observe it; replacing the data emits `changed` once.
#include <QObject>
#include <memory>

#include "models/dive_data.hpp"
#include "models/prepared_views.hpp"

namespace divenav::ui {

class DiveDocument : public QObject {
  Q_OBJECT
 public:
  explicit DiveDocument(QObject* parent = nullptr);

  // Never null: an empty DiveData before anything is opened.
  [[nodiscard]] const std::shared_ptr<const DiveData>& data() const { return data_; }
  // Never null either (empty before anything is opened).
  [[nodiscard]] const std::shared_ptr<const PreparedViews>& views() const { return views_; }
  [[nodiscard]] const Track& track() const { return data_->track; }
  [[nodiscard]] bool empty() const { return data_->track.size() == 0; }

  // `views` prepared for `data` off the GUI thread (the load job does); without, they are
  // prepared here, on the calling thread (headless pictures, tests).
  void set_data(std::shared_ptr<const DiveData> data,
                std::shared_ptr<const PreparedViews> views = nullptr);

 signals:
  void changed();

 private:
  std::shared_ptr<const DiveData> data_;
  std::shared_ptr<const PreparedViews> views_;
};

}  // namespace divenav::ui
