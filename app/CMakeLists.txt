# vizir-cli: headless batch. Each subcommand is one file in cli/ that registers itself.
# The subcommands without Qt are an object library (objects, so that their static registrations
# are kept) shared with the command fuzzer (tests/fuzz/cli_fuzz.cpp), which runs them in-process.
file(GLOB VIZIR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM VIZIR_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(vizir_cli_commands OBJECT ${VIZIR_CLI_SOURCES})
target_link_libraries(vizir_cli_commands PUBLIC vizir_core)
add_executable(vizir-cli cli/main.cpp)
target_link_libraries(vizir-cli PRIVATE vizir_cli_commands vizir_core)

if(VIZIR_GUI)
  file(GLOB VIZIR_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
  if(VIZIR_GUI_SOURCES)
    add_executable(vizir ${VIZIR_GUI_SOURCES})
    target_link_libraries(vizir PRIVATE vizir_ui)
  endif()
endif()
if(TARGET vizir)
  target_compile_definitions(vizir PRIVATE VIZIR_VERSION="${PROJECT_VERSION}")
endif()

# The rendering subcommands (render, map-frame) exist only in the Qt build.
if(TARGET vizir_render)
  file(GLOB VIZIR_CLI_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/render/*.cpp)
  target_sources(vizir-cli PRIVATE ${VIZIR_CLI_RENDER_SOURCES})
  target_link_libraries(vizir-cli PRIVATE vizir_render Qt6::Concurrent)  # no Widgets
  add_dependencies(vizir-cli qosmesa)
endif()
