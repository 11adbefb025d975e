# ctest layers.cli_links_no_widgets: vizir-cli (with its render commands) needs Qt Gui and no Qt
# Widgets, directly or through any library it loads (the transitive closure, as ldd shows it).
# -DBINARY=path of vizir-cli.
file(GET_RUNTIME_DEPENDENCIES EXECUTABLES ${BINARY} RESOLVED_DEPENDENCIES_VAR libs
     UNRESOLVED_DEPENDENCIES_VAR unresolved)
if(unresolved)
  message(FATAL_ERROR "${BINARY}: unresolved libraries: ${unresolved}")
endif()
list(FILTER libs INCLUDE REGEX "libQt6")
set(gui ${libs})
list(FILTER gui INCLUDE REGEX "libQt6Gui\\.so")
if(NOT gui)
  message(FATAL_ERROR "${BINARY} does not load libQt6Gui (the scan is not seeing Qt): ${libs}")
endif()
set(widgets ${libs})
list(FILTER widgets INCLUDE REGEX "libQt6[A-Za-z0-9]*Widgets")
if(widgets)
  message(FATAL_ERROR "${BINARY} loads ${widgets}: the CLI must link no Widgets (Qt libraries: ${libs})")
endif()
list(LENGTH libs n)
message(STATUS "${BINARY}: ${n} Qt libraries, none of them Widgets")
