# vizir-cli render with the scenario's "view" section: demo with a chase view renders with and
# without --view chase, and a free scenario's view renders; --view free without a free view and
# an unknown --view exit 2. Frames of one state agree from run to run to rounding
# (scripts/same_picture.cmake, as render_repeat.cmake asserts), so the camera chosen is compared
# here too: --view chase on a chase scenario keeps the scenario's camera (the same picture as
# without --view), --view orbit replaces it (another picture).
if(NOT CMAKE_SCRIPT_MODE_FILE)
  if(TARGET vizir_render)
    add_test(NAME cli.render.mission_view
             COMMAND ${CMAKE_COMMAND} -DVIZIR_CLI=${VIZIR_CLI} -DDIFF=$<TARGET_FILE:vizir_image_diff>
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
include(${CMAKE_CURRENT_LIST_DIR}/scripts/same_picture.cmake)
vizir_compare_pictures(${WORK}/own/frame_00000.png ${WORK}/own_chase/frame_00000.png SAME)
vizir_compare_pictures(${WORK}/own/frame_00000.png ${WORK}/own_orbit/frame_00000.png DIFFERENT)
vizir_compare_pictures(${WORK}/own/frame_00000.png ${WORK}/free/frame_00000.png DIFFERENT)
message(STATUS "ok: frames with the scenario's views; --view chase keeps its camera, orbit does not")
