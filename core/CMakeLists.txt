# The Qt-free numerical core. One concept a file; sources are picked up by directory.
file(GLOB_RECURSE VIZIR_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vizir_core STATIC ${VIZIR_CORE_SOURCES})
target_include_directories(vizir_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vizir_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      PkgConfig::ERFA PkgConfig::GEOGRAPHICLIB PkgConfig::PUGIXML Threads::Threads)
set_target_properties(vizir_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
