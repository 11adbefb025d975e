#include "ui/render/headless_platform.hpp"

#include <QByteArray>
#include <QtGlobal>
#include <climits>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace vizir::render {

bool selectOsmesaPlatformUnlessSet() {
  if (!qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) return false;
  char exe[PATH_MAX] = {};
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  const std::filesystem::path dir =
      n > 0 ? std::filesystem::path(std::string(exe, size_t(n))).parent_path() : ".";
  const std::filesystem::path plugins = dir.parent_path() / "plugins" / "platforms";
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM_PLUGIN_PATH"))
    qputenv("QT_QPA_PLATFORM_PLUGIN_PATH", QByteArray::fromStdString(plugins.string()));
  qputenv("QT_QPA_PLATFORM", "osmesa");
  return true;
}

bool haveDisplay() {
  return !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

}  // namespace vizir::render
