#include "window/recent_files.hpp"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <QStringList>

namespace divenav::ui {

namespace {
const char* const kRecentKey = "recent_files";
const char* const kDirectoryKey = "last_directory";
}  // namespace

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), menu_(menu) {
  rebuild_menu();
}

QString RecentFiles::last_directory() {
  return QSettings().value(kDirectoryKey, QDir::homePath()).toString();
}

void RecentFiles::remember_directory(const QString& file) {
  QSettings().setValue(kDirectoryKey, QFileInfo(file).absolutePath());
}

void RecentFiles::remember(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(kRecentKey).toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kMaxFiles) recent.removeLast();
  settings.setValue(kRecentKey, recent);
  rebuild_menu();
}

void RecentFiles::rebuild_menu() {
  menu_->clear();
  const QStringList recent = QSettings().value(kRecentKey).toStringList();
  for (int i = 0; i < recent.size(); ++i) {
    QAction* action = menu_->addAction(QString("&%1  %2").arg(i + 1).arg(recent[i]));
    const QString path = recent[i];
    connect(action, &QAction::triggered, this, [this, path] { emit open_requested(path); });
  }
  if (recent.isEmpty()) menu_->addAction(tr("(none yet)"))->setEnabled(false);
  menu_->addSeparator();
  connect(menu_->addAction(tr("Clear list")), &QAction::triggered, this, [this] {
    QSettings().remove(kRecentKey);
    rebuild_menu();
  });
}

}  // namespace divenav::ui
