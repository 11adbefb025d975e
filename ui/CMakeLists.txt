# Qt layers. vizir_ui: widgets (main window, panels, dialogs) on top of core.
file(GLOB_RECURSE VIZIR_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
# platform/ (the osmesa plugin) and render/ (the Qt 3D scene, no Widgets) are libraries of their own.
list(FILTER VIZIR_UI_SOURCES EXCLUDE REGEX "/ui/(platform|render)/")
add_subdirectory(platform/osmesa)
add_subdirectory(render)
add_library(vizir_ui STATIC ${VIZIR_UI_SOURCES})
target_include_directories(vizir_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vizir_ui PUBLIC vizir_core vizir_render Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Charts
                      Qt6::Concurrent)
