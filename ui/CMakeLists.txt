# Qt layers. vizir_ui: widgets (main window, panels, dialogs) on top of core.
file(GLOB_RECURSE VIZIR_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
# platform/ (the osmesa plugin) and render/ (the Qt 3D scene, no Widgets) are libraries of their own.
list(FILTER VIZIR_UI_SOURCES EXCLUDE REGEX "/ui/(platform|render)/")
# What `vizir-cli map-frame` draws with (the map's model, projection and painter, the route points
# and the guidance worker the model holds) needs Qt Gui only: it is compiled into vizir_render, so
# that vizir-cli links no Widgets (ctest layers.cli_links_no_widgets).
set(VIZIR_RENDER_MAP_SOURCES "")
foreach(f map/map_model map/map_painter map/map_view map/targets_layer targets/target_verdicts
          document/route_points worker/guidance_worker worker/mission_computation)
  list(APPEND VIZIR_RENDER_MAP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${f}.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${f}.hpp)
endforeach()
list(REMOVE_ITEM VIZIR_UI_SOURCES ${VIZIR_RENDER_MAP_SOURCES})
add_subdirectory(platform/osmesa)
add_subdirectory(render)
add_library(vizir_ui STATIC ${VIZIR_UI_SOURCES})
target_include_directories(vizir_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vizir_ui PUBLIC vizir_core vizir_render Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Charts
                      Qt6::Concurrent)
