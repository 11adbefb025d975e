# vizir-cli: headless batch. Each subcommand is one file in cli/ that registers itself.
file(GLOB VIZIR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(vizir-cli ${VIZIR_CLI_SOURCES})
target_link_libraries(vizir-cli PRIVATE vizir_core)

if(VIZIR_GUI)
  file(GLOB VIZIR_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
  if(VIZIR_GUI_SOURCES)
    add_executable(vizir ${VIZIR_GUI_SOURCES})
    target_link_libraries(vizir PRIVATE vizir_ui)
  endif()
endif()
