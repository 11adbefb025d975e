// The Qt application of the rendering subcommands: loads the project's osmesa platform plugin
// (found at <exe dir>/../plugins/platforms) unless QT_QPA_PLATFORM is already set, so
// `vizir-cli render` needs no X server and no GPU.
#pragma once

#include <QGuiApplication>
#include <memory>

namespace vizir::cli {

std::unique_ptr<QGuiApplication> makeHeadlessApplication();

/// "1280x720" -> QSize; InputError naming the option otherwise (16..8192 each side).
QSize parseSize(const std::string& option, const std::string& text);

}  // namespace vizir::cli
