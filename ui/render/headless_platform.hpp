// The project's osmesa Qt platform (ui/platform/osmesa): selected for headless work so Qt 3D gets
// an OpenGL context with no X server and no GPU (doc/rendering.md §2). The plugin is looked up at
// <exe dir>/../plugins/platforms, where the build puts it.
#pragma once

namespace vizir::render {

/// Selects the osmesa platform unless QT_QPA_PLATFORM is set (the user's choice wins). Call
/// before the QGuiApplication is created. Returns true when it selected osmesa.
bool selectOsmesaPlatformUnlessSet();

/// True when a display server is there for the default platform (DISPLAY or WAYLAND_DISPLAY).
bool haveDisplay();

}  // namespace vizir::render
