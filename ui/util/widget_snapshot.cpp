#include "ui/util/widget_snapshot.hpp"

#include <QImage>
#include <QPixmap>
#include <QSaveFile>
#include <QWidget>
#include <stdexcept>

namespace vizir::ui {

void saveWidgetPng(QWidget* w, const QString& path) { saveImagePng(w->grab().toImage(), path); }

void saveImagePng(const QImage& img, const QString& path) {
  if (img.isNull()) throw std::runtime_error(path.toStdString() + ": nothing to grab");
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly))
    throw std::runtime_error(path.toStdString() + ": " + f.errorString().toStdString());
  if (!img.save(&f, "PNG")) {
    f.cancelWriting();
    throw std::runtime_error(path.toStdString() + ": cannot encode PNG");
  }
  if (!f.commit()) throw std::runtime_error(path.toStdString() + ": " + f.errorString().toStdString());
}

}  // namespace vizir::ui
