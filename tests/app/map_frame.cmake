# vizir-cli map-frame: the GUI's map painted headless into a PNG of the asked size, written
# atomically (no temp file left); an --at-time outside the computed span exits 2, nothing written.
# Included by tests/app/CMakeLists.txt it registers the tests; run with -P it is the check.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  if(TARGET vizir_render)
    set(VIZIR_DEMO ${PROJECT_SOURCE_DIR}/resources/missions/demo.json)
    add_test(NAME cli.map_frame.png
             COMMAND ${CMAKE_COMMAND} -DVIZIR_CLI=${VIZIR_CLI} -DMISSION=${VIZIR_DEMO}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/map_frame -P ${CMAKE_CURRENT_LIST_FILE})
    add_test(NAME cli.map_frame.bad_time
             COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI} -DEXPECT_RC=2
                     "-DEXPECT_STDERR=--at-time: 1e8 is outside"
                     "-DARGS=map-frame;${VIZIR_DEMO};--at-time;1e8;--out;${CMAKE_CURRENT_BINARY_DIR}/map_bad.png"
                     -P ${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake)
    set_tests_properties(cli.map_frame.png cli.map_frame.bad_time PROPERTIES LABELS render
                         TIMEOUT 300)
  endif()
  return()
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(ENV{QT_QPA_PLATFORM} "")
execute_process(COMMAND ${VIZIR_CLI} map-frame ${MISSION} --at-time 600 --size 320x160
                        --out ${WORK}/map.png
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "map-frame failed (${rc}): ${err}")
endif()
file(GLOB files ${WORK}/*)
if(NOT files STREQUAL "${WORK}/map.png")
  message(FATAL_ERROR "expected map.png only, got ${files}")
endif()
file(READ ${WORK}/map.png header LIMIT 24 HEX)
# PNG signature, IHDR, width 320 (0x140) and height 160 (0xa0)
if(NOT header MATCHES "^89504e470d0a1a0a0000000d494844520000014000000[0]a0$")
  message(FATAL_ERROR "not a 320x160 PNG: ${header}")
endif()
file(SIZE ${WORK}/map.png bytes)
if(bytes LESS 20000)  # the day image, not a blank picture
  message(FATAL_ERROR "map.png has only ${bytes} bytes")
endif()
message(STATUS "ok: map.png ${bytes} bytes")
