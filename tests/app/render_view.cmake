# vizir-cli render with the scenario's "view" section: demo with a chase view renders with and
# without --view chase, and a free scenario's view renders; --view free without a free view and
# an unknown --view exit 2. Frames are byte-identical from run to run (render_repeat.cmake), so
# the camera chosen is compared here too: --view chase on a chase scenario keeps the scenario's
# camera (the same bytes as without --view), --view orbit replaces it (other bytes).
if(NOT CMAKE_SCRIPT_MODE_FILE)
  if(TARGET vizir_render)
    add_test(NAME cli.render.mission_view
             COMMAND ${CMAKE_COMMAND} -DVIZIR_CLI=${VIZIR_CLI}
                     -DMISSION=${VIZIR_TEST_DATA}/valid/demo_chase_view.json
                     -DFREE=${VIZIR_TEST_DATA}/valid/demo_free_view.json
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/render_view -P
                     ${CMAKE_CURRENT_LIST_FILE})
    add_test(NAME cli.render.free_without_free_view
             COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI} -DEXPECT_RC=2
                     "-DEXPECT_STDERR=--view free: the mission has no free view"
                     "-DARGS=render;${PROJECT_SOURCE_DIR}/resources/missions/demo.json;--view;free;--out;${CMAKE_CURRENT_BINARY_DIR}/render_nofree"
                     -P ${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake)
    add_test(NAME cli.render.unknown_view
             COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI} -DEXPECT_RC=2
                     "-DEXPECT_STDERR=--view 'cockpit': expected orbit, chase, sensor or free"
                     "-DARGS=render;${PROJECT_SOURCE_DIR}/resources/missions/demo.json;--view;cockpit;--out;${CMAKE_CURRENT_BINARY_DIR}/render_badview"
                     -P ${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake)
    set_tests_properties(cli.render.mission_view cli.render.free_without_free_view
                         cli.render.unknown_view PROPERTIES LABELS render TIMEOUT 300)
  endif()
  return()
endif()
file(REMOVE_RECURSE ${WORK})
set(ENV{QT_QPA_PLATFORM} "")
function(render_one name mission)
  execute_process(COMMAND ${VIZIR_CLI} render ${mission} --from 720 --to 720 --size 160x90
                          --out ${WORK}/${name} ${ARGN}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "render ${name} failed (${rc}): ${err}")
  endif()
  if(NOT EXISTS ${WORK}/${name}/frame_00000.png)
    message(FATAL_ERROR "render ${name}: no frame_00000.png")
  endif()
endfunction()
render_one(own ${MISSION})
render_one(own_chase ${MISSION} --view chase)
render_one(own_orbit ${MISSION} --view orbit)
render_one(free ${FREE})
function(compare a b expect_same)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/${a}/frame_00000.png
                          ${WORK}/${b}/frame_00000.png RESULT_VARIABLE differ)
  if(expect_same AND NOT differ EQUAL 0)
    message(FATAL_ERROR "${a} and ${b} should be the same frame (the same camera)")
  elseif(NOT expect_same AND differ EQUAL 0)
    message(FATAL_ERROR "${a} and ${b} should differ (another camera)")
  endif()
endfunction()
compare(own own_chase TRUE)
compare(own own_orbit FALSE)
compare(own free FALSE)
message(STATUS "ok: frames with the scenario's views; --view chase keeps its camera, orbit does not")
