# vizir_render: the animation's scene (pure SceneState from the results, the Qt 3D adapter,
# offscreen rendering, overlay) and the 2D map painter with its model (VIZIR_RENDER_MAP_SOURCES,
# listed in ui/CMakeLists.txt). Qt Gui + Qt 3D, no Widgets.
file(GLOB VIZIR_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(vizir_render STATIC ${VIZIR_RENDER_SOURCES} ${VIZIR_RENDER_MAP_SOURCES})
target_include_directories(vizir_render PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa directly for the benchmark's plain-OpenGL baseline (osmesa_earth_baseline.hpp).
if(NOT TARGET PkgConfig::OSMESA)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()
target_link_libraries(vizir_render PUBLIC vizir_core Qt6::Gui Qt6::OpenGL Qt6::3DCore
                      Qt6::3DRender Qt6::3DExtras PRIVATE PkgConfig::OSMESA)
