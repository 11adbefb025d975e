// PNG of a widget as it is on screen, written atomically (QSaveFile: temporary name, then
// rename), for `vizir --screenshot` and for tests.
#pragma once

#include <QString>

class QImage;
class QWidget;

namespace vizir::ui {

/// Grabs `w` with QWidget::grab and saves it as PNG to `path`. Throws std::runtime_error naming
/// the path on failure; an older file at `path` is then untouched.
void saveWidgetPng(QWidget* w, const QString& path);
/// The same for an image.
void saveImagePng(const QImage& img, const QString& path);

}  // namespace vizir::ui
