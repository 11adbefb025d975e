# The `osmesa` Qt platform plugin (doc/rendering.md): built against the same Qt as the application
# (it uses Qt's private platform API) into <build>/plugins/platforms.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(qosmesa MODULE osmesa_plugin.cpp osmesa_integration.cpp osmesa_integration.hpp
            osmesa_context.cpp osmesa_context.hpp osmesa_surfaces.cpp osmesa_surfaces.hpp)
target_include_directories(qosmesa PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(qosmesa PRIVATE Qt6::Gui Qt6::GuiPrivate PkgConfig::OSMESA)
set_target_properties(qosmesa PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins/platforms AUTOMOC ON)
set(VIZIR_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins CACHE INTERNAL "Qt plugins built here")
