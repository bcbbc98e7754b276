#pragma once
// Where the open dive's session file is (what File > Save writes to) and whether the view
// settings changed since it was saved or opened; writes sessions and asks before a close
// loses changes.
#include <QObject>
#include <QString>
#include <functional>

#include "models/dive_data.hpp"
#include "models/session_file.hpp"
#include "models/view_state.hpp"

class QWidget;

namespace divenav::ui {

class SessionKeeper : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;

  [[nodiscard]] const QString& path() const { return path_; }
  [[nodiscard]] bool modified() const { return modified_; }

  // A dive was opened: from the session at `session_path` (empty for anything else).
  void opened(const QString& session_path);
  void mark_modified();

  // Throws std::runtime_error naming the file when it cannot be written.
  void save_to(const QString& path, const DiveData& data, const ViewState& view,
               const SessionExtras& extras = {});

  // Before the window closes: false when the user cancels. `save` writes the session.
  [[nodiscard]] bool confirm_close(QWidget* parent, const std::function<void()>& save);

 signals:
  // The title should show (or stop showing) that something is unsaved.
  void state_changed();

 private:
  QString path_;
  bool modified_ = false;
};

}  // namespace divenav::ui
