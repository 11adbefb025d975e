#include "ui/document/recent_files.hpp"

#include <QFileInfo>

namespace vizir::ui {

namespace {
const char* const kKey = "recentFiles";
}

RecentFiles::RecentFiles(QSettings* settings) : settings_(settings ? settings : &own_) {}

QStringList RecentFiles::files() const {
  QStringList list = settings_->value(kKey).toStringList();
  list.removeAll(QString());
  while (list.size() > kMaxEntries) list.removeLast();
  return list;
}

void RecentFiles::add(const QString& path) {
  const QString abs = QFileInfo(path).absoluteFilePath();
  QStringList list = files();
  list.removeAll(abs);
  list.prepend(abs);
  write(list);
}

void RecentFiles::remove(const QString& path) {
  QStringList list = files();
  list.removeAll(QFileInfo(path).absoluteFilePath());
  list.removeAll(path);
  write(list);
}

void RecentFiles::clear() { write({}); }

void RecentFiles::write(const QStringList& files) {
  QStringList list = files;
  while (list.size() > kMaxEntries) list.removeLast();
  settings_->setValue(kKey, list);
  settings_->sync();
}

}  // namespace vizir::ui
