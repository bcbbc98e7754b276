#include "window/session_keeper.hpp"

#include <QMessageBox>

#include "models/session_file.hpp"

namespace divenav::ui {

void SessionKeeper::opened(const QString& session_path) {
  path_ = session_path;
  modified_ = false;
  emit state_changed();
}

void SessionKeeper::mark_modified() {
  modified_ = true;
  emit state_changed();
}

void SessionKeeper::save_to(const QString& path, const DiveData& data, const ViewState& view,
                            const SessionExtras& extras) {
  write_session(std::filesystem::path(path.toStdString()), data, view, extras);
  path_ = path;
  modified_ = false;
  emit state_changed();
}

bool SessionKeeper::confirm_close(QWidget* parent, const std::function<void()>& save) {
  if (!modified_ || path_.isEmpty()) return true;
  const auto answer =
      QMessageBox::question(parent, tr("Save the session?"),
                            tr("The view settings of %1 changed since it was saved.").arg(path_),
                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) save();
  return true;
}

}  // namespace divenav::ui
