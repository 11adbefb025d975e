# Hostile input, no data lost: outputs that would overwrite an input or another
# output, unwritable names, directories given as inputs (outputs_refused.cmake); every output of a
# run appears together or not at all; an interrupted run leaves no temporary (sigterm_cleanup.sh);
# work limits and nesting depth refused by check with the JSON pointer. vizir_cli_expect() comes
# from check.cmake.
set(VIZIR_TRUST_WORK ${CMAKE_CURRENT_BINARY_DIR}/trust_work)
add_test(NAME cli_outputs_refused
         COMMAND ${CMAKE_COMMAND} -DCLI=${VIZIR_CLI} -DSCENARIO=${PROJECT_SOURCE_DIR}/resources/missions/demo.json
                 -DWORK=${VIZIR_TRUST_WORK}/outputs -P ${CMAKE_CURRENT_LIST_DIR}/scripts/outputs_refused.cmake)
set_tests_properties(cli_outputs_refused PROPERTIES LABELS cli)
add_test(NAME cli_sigterm_leaves_no_temporary
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/scripts/sigterm_cleanup.sh ${VIZIR_CLI}
                 ${PROJECT_SOURCE_DIR}/resources/missions/demo.json ${VIZIR_TRUST_WORK}/sigterm)
set_tests_properties(cli_sigterm_leaves_no_temporary PROPERTIES LABELS cli)
add_test(NAME cli_check_deep_nesting
         COMMAND ${CMAKE_COMMAND} -DCLI=${VIZIR_CLI} -DWORK=${VIZIR_TRUST_WORK}/deep
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/deep_nesting.cmake)
set_tests_properties(cli_check_deep_nesting PROPERTIES LABELS cli)
# /dev/null stays a device: written in place, twice in one run is no conflict.
vizir_cli_expect(cli_outputs_dev_null 0 "" simulate ${PROJECT_SOURCE_DIR}/resources/missions/demo.json
                 --route 0 --step 1 --out /dev/null --summary /dev/null)
# --step of an output beyond the row limit: refused naming the option.
vizir_cli_expect(cli_guidance_rows_limit 2 "option --step: the guidance every .* makes [0-9]+ rows, beyond the limit of 10000000"
                 guidance ${VIZIR_TEST_DATA}/simulate/long_track.json --step 0.0001 --out ${VIZIR_TRUST_WORK}/never.csv)
vizir_cli_expect(cli_imv_map_grid_limit 2 "option --step-deg: .* samples a side, beyond the limit of 1001"
                 imv-map ${PROJECT_SOURCE_DIR}/resources/missions/demo.json --grid-deg 89 --step-deg 0.001
                 --out ${VIZIR_TRUST_WORK}/never.csv)
if(VIZIR_GUI)
  vizir_cli_expect(cli_render_frames_limit 2 "frames, beyond the limit of 100000"
                   render ${PROJECT_SOURCE_DIR}/resources/missions/demo.json --route 0 --from 0 --to 1e6 --fps 1
                   --out ${VIZIR_TRUST_WORK}/frames)
endif()
