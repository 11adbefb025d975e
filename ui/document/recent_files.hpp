// Most-recently-used mission files, newest first, kept in QSettings under "recentFiles".
// Plain logic without widgets so it is testable; MainWindow builds the Open Recent menu from it.
#pragma once

#include <QSettings>
#include <QStringList>

namespace vizir::ui {

class RecentFiles {
 public:
  static constexpr int kMaxEntries = 8;

  /// Uses `settings` (not owned) if given, else a default QSettings of the application.
  explicit RecentFiles(QSettings* settings = nullptr);

  QStringList files() const;
  /// Puts `path` (made absolute) first, removes an older copy of it, caps at kMaxEntries.
  void add(const QString& path);
  void remove(const QString& path);
  void clear();

 private:
  void write(const QStringList& files);

  QSettings* settings_;
  QSettings own_;
};

}  // namespace vizir::ui
