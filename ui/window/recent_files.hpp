#pragma once
// The File > Open recent menu and the folder the file dialogs start in, both kept in QSettings.
#include <QObject>
#include <QString>

class QMenu;

namespace divenav::ui {

class RecentFiles : public QObject {
  Q_OBJECT
 public:
  static constexpr int kMaxFiles = 8;
  // Fills `menu` (owned by the caller) and keeps it current.
  RecentFiles(QMenu* menu, QObject* parent = nullptr);

  // `path` goes to the top of the list (absolute), the oldest falls off.
  void remember(const QString& path);

  // Where the file dialogs open, and remembering the folder of a file just chosen.
  [[nodiscard]] static QString last_directory();
  static void remember_directory(const QString& file);

 signals:
  void open_requested(const QString& path);

 private:
  void rebuild_menu();

  QMenu* menu_;
};

}  // namespace divenav::ui
