# Targets, opportunities and a day's plan.
set(_demo ${PROJECT_SOURCE_DIR}/resources/missions/demo.json)
set(_targets ${PROJECT_SOURCE_DIR}/resources/targets/demo_targets.geojson)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/targets_work)
file(MAKE_DIRECTORY ${_work})

# A day of the demo's targets: the header and a row per window.
add_test(NAME cli_opportunities_demo_day
         COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI}
                 "-DARGS=opportunities;${_demo};--targets;${_targets};--from;0;--to;86400;--out;${_work}/windows.csv"
                 -DEXPECT_RC=0 -P ${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake)
add_test(NAME cli_opportunities_demo_day_rows
         COMMAND ${CMAKE_COMMAND} -DCSV=${_work}/windows.csv -P ${CMAKE_CURRENT_LIST_DIR}/scripts/opportunities_rows.cmake)
set_tests_properties(cli_opportunities_demo_day_rows PROPERTIES DEPENDS cli_opportunities_demo_day)

# Bad input: exit 2, the file and the feature's pointer, nothing written.
add_test(NAME cli_opportunities_bad_geojson
         COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI}
                 "-DARGS=opportunities;${_demo};--targets;${VIZIR_TEST_DATA}/targets/bad_geometry.geojson;--out;${_work}/never_windows.csv"
                 -DEXPECT_RC=2 "-DEXPECT_STDERR=bad_geometry.geojson: /features/1/geometry/type: geometry type \"LineString\" is not a target"
                 -P ${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake)
add_test(NAME cli_opportunities_bad_span
         COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI}
                 "-DARGS=opportunities;${_demo};--targets;${_targets};--from;100;--to;50;--out;${_work}/never_windows.csv"
                 -DEXPECT_RC=2 "-DEXPECT_STDERR=option --to: .* is not after --from"
                 -P ${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake)
add_test(NAME cli_opportunities_no_targets
         COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI}
                 "-DARGS=opportunities;${_demo};--out;${_work}/never_windows.csv"
                 -DEXPECT_RC=2 "-DEXPECT_STDERR=demo.json: /targets: no target"
                 -P ${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake)

# Six hours of the demo's targets planned; the result passes check, guidance and simulate.
add_test(NAME cli_plan_passes_check_guidance_simulate
         COMMAND ${CMAKE_COMMAND} -DCLI=${VIZIR_CLI} -DSCENARIO=${_demo} -DTARGETS=${_targets}
                 -DFROM=0 -DTO=21600 -DWORK=${_work}/plan
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/plan_chain.cmake)
set_tests_properties(cli_opportunities_demo_day cli_opportunities_demo_day_rows cli_opportunities_bad_geojson
                     cli_opportunities_bad_span cli_opportunities_no_targets
                     cli_plan_passes_check_guidance_simulate PROPERTIES LABELS cli)
