#include "app/cli/render/qt_headless.hpp"

#include "core/util/errors.hpp"
#include "ui/render/headless_platform.hpp"
#include "ui/render/scene_renderer.hpp"

namespace vizir::cli {

std::unique_ptr<QGuiApplication> makeHeadlessApplication() {
  render::selectOsmesaPlatformUnlessSet();
  render::prepareRenderEnvironment();
  static int argc = 1;
  static char name[] = "vizir-cli";
  static char* argv[] = {name, nullptr};
  return std::make_unique<QGuiApplication>(argc, argv);
}

QSize parseSize(const std::string& option, const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 ||
      h < 16 || w > 8192 || h > 8192)
    throw InputError("--" + option + " '" + text + "': expected WxH, 16 to 8192 pixels each");
  return {w, h};
}

}  // namespace vizir::cli
