# The Qt-free numerical core. One concept a file; sources are picked up by directory, and each
# directory belongs to one layer (core/layers.cmake). Each layer is a static library that links
# the layer below and compiles against an include root holding only its own and the lower
# layers' directories (symbolic links under the build tree), so that an include of a higher
# layer fails to compile. `vizir_core` (installed as Vizir::core) is all of them.
include(${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)
include(GNUInstallDirs)

set(VIZIR_CORE_LAYER_DEPS_base Eigen3::Eigen PkgConfig::ERFA PkgConfig::GEOGRAPHICLIB Threads::Threads)
set(VIZIR_CORE_LAYER_DEPS_scenario nlohmann_json::nlohmann_json)
set(VIZIR_CORE_LAYER_DEPS_geometry PkgConfig::PUGIXML)

# Every directory of core/ is in a layer: one left out would silently not be built.
set(declared "")
foreach(layer IN LISTS VIZIR_CORE_LAYERS)
  list(APPEND declared ${VIZIR_CORE_LAYER_${layer}})
endforeach()
file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child IN LISTS children)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND NOT child IN_LIST declared)
    message(FATAL_ERROR "core/${child}/ is in no layer: add it to core/layers.cmake")
  endif()
endforeach()

set(VIZIR_CORE_TARGETS "")
set(below_roots "")
set(below_target "")
foreach(layer IN LISTS VIZIR_CORE_LAYERS)
  set(root ${CMAKE_CURRENT_BINARY_DIR}/layer_include/${layer})
  file(GLOB stale_links ${root}/core/*)  # links of a previous configure (file(REMOVE) drops a
  if(stale_links)                        # link, never what it points to)
    file(REMOVE ${stale_links})
  endif()
  file(MAKE_DIRECTORY ${root}/core)
  set(sources "")
  foreach(dir IN LISTS VIZIR_CORE_LAYER_${layer})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${dir} ${root}/core/${dir} SYMBOLIC)
    file(GLOB_RECURSE dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  set(target vizir_core_${layer})
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PRIVATE ${root} ${below_roots}
                             INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vizir> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${below_target} ${VIZIR_CORE_LAYER_DEPS_${layer}})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON AUTOMOC OFF
                        EXPORT_NAME core_${layer} OUTPUT_NAME vizir_core_${layer})
  list(APPEND VIZIR_CORE_TARGETS ${target})
  list(APPEND below_roots ${root})
  set(below_target ${target})
endforeach()

# The umbrella the app, the UI and the tests link (and consumers, as Vizir::core).
add_library(vizir_core INTERFACE)
target_include_directories(vizir_core INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vizir> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vizir_core INTERFACE ${below_target})
set_target_properties(vizir_core PROPERTIES EXPORT_NAME core)
add_library(Vizir::core ALIAS vizir_core)
list(APPEND VIZIR_CORE_TARGETS vizir_core)
set(VIZIR_CORE_TARGETS ${VIZIR_CORE_TARGETS} PARENT_SCOPE)

# cmake --install: the layers' libraries, the headers under include/vizir/core/..., and the
# package (find_package(Vizir), Vizir::core; tests/consumer builds against it).
include(CMakePackageConfigHelpers)
install(TARGETS ${VIZIR_CORE_TARGETS} EXPORT VizirTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vizir/core
        FILES_MATCHING PATTERN "*.hpp")
set(VIZIR_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Vizir)
install(EXPORT VizirTargets NAMESPACE Vizir:: DESTINATION ${VIZIR_PACKAGE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/VizirConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/VizirConfig.cmake
                              INSTALL_DESTINATION ${VIZIR_PACKAGE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/VizirConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/VizirConfig.cmake
        ${CMAKE_CURRENT_BINARY_DIR}/VizirConfigVersion.cmake DESTINATION ${VIZIR_PACKAGE_DIR})
