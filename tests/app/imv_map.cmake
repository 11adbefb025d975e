# vizir-cli imv-map: help, bad options (exit 2, nothing written), and a small map of the seed's
# setting whose header and row count are checked.
add_test(NAME cli_imv_map_help COMMAND ${VIZIR_CLI} imv-map --help)
set_tests_properties(cli_imv_map_help PROPERTIES
  PASS_REGULAR_EXPRESSION "usage: vizir-cli imv-map SCENARIO.*psi_exact_deg" LABELS cli)
vizir_cli_expect(cli_imv_map_bad_law 2 "--law sideways: expected alignment or optimal"
                 imv-map ${VIZIR_TEST_DATA}/valid/seed002_fig5.json --law sideways)
vizir_cli_expect(cli_imv_map_bad_array 2 "--array 7: the camera has 3 arrays"
                 imv-map ${VIZIR_TEST_DATA}/valid/seed002_fig5.json --array 7
                 --out ${CMAKE_CURRENT_BINARY_DIR}/never_written.csv)
add_test(NAME cli_imv_map_small
         COMMAND ${CMAKE_COMMAND} -DCLI=${VIZIR_CLI} -DSCENARIO=${VIZIR_TEST_DATA}/valid/seed002_fig5.json
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/imv_map_small.csv -P ${CMAKE_CURRENT_LIST_DIR}/scripts/imv_map_run.cmake)
set_tests_properties(cli_imv_map_small PROPERTIES LABELS cli)
