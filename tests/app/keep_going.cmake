# Each route stands alone. The demo with two unreachable routes added (sight 80 deg off
# nadir, at 820 s and 1200 s): without --keep-going guidance and simulate exit 2, write nothing
# and list BOTH routes with the file and pointer; with it they warn about both and write exactly
# the demo's own files (the plan and the one loop of the reachable routes).
add_test(NAME cli_keep_going
         COMMAND ${CMAKE_COMMAND} -DCLI=${VIZIR_CLI} -DSCENARIO=${PROJECT_SOURCE_DIR}/resources/missions/demo.json
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/keep_going_work
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/keep_going_check.cmake)
set_tests_properties(cli_keep_going PROPERTIES LABELS cli)
