// gtest main for the rendering tests: one QGuiApplication (the platform comes from the
// environment ctest sets: QT_QPA_PLATFORM=osmesa and its plugin path, or xcb under Xvfb).
#include <QApplication>
#include <gtest/gtest.h>

#include "ui/render/scene_renderer.hpp"

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  vizir::render::prepareRenderEnvironment();
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
