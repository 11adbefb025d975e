# vizir-cli czml and report: bad input exits 2 with the option or the file named and writes nothing (the
# scene itself is read back independently in readback.cmake: modes czml and kml).
vizir_cli_expect(cli_czml_bad_format 2 "--format: expected czml or kml, got 'kmz'" czml
                 ${PROJECT_SOURCE_DIR}/resources/missions/demo.json --format kmz --out ${CMAKE_CURRENT_BINARY_DIR}/never.czml)
vizir_cli_expect(cli_czml_no_route 2 "minimal_sso\\.json: /routes: the mission has no route to guide" czml
                 ${VIZIR_TEST_DATA}/valid/minimal_sso.json --out ${CMAKE_CURRENT_BINARY_DIR}/never.czml)
vizir_cli_expect(cli_czml_out_is_input 2 "demo\\.json" czml
                 ${PROJECT_SOURCE_DIR}/resources/missions/demo.json --out ${PROJECT_SOURCE_DIR}/resources/missions/demo.json)

# CesiumJS's own CZML reader loads the demo's scene (tests/cesium; setup.sh installs CesiumJS from
# npm): skipped, saying so, when it is not installed.
find_program(VIZIR_NODE node)
add_test(NAME cli.czml_cesium_load
         COMMAND ${CMAKE_COMMAND} -DCLI=${VIZIR_CLI} -DNODE=${VIZIR_NODE} -DDEMO=${PROJECT_SOURCE_DIR}/resources/missions/demo.json
                 -DCESIUM=${PROJECT_SOURCE_DIR}/tests/cesium -DWORK=${CMAKE_CURRENT_BINARY_DIR}/czml_cesium
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/czml_cesium.cmake)
set_tests_properties(cli.czml_cesium_load PROPERTIES LABELS cli SKIP_REGULAR_EXPRESSION "VIZIR_SKIP:")
if(VIZIR_GUI)
  vizir_cli_expect(cli_report_no_route 2 "minimal_sso\\.json: no route has an answer" report
                   ${VIZIR_TEST_DATA}/valid/minimal_sso.json --out ${CMAKE_CURRENT_BINARY_DIR}/never_report)
  vizir_cli_expect(cli_report_bad_runs 2 "option --monte-carlo: -1 is outside" report
                   ${PROJECT_SOURCE_DIR}/resources/missions/demo.json --monte-carlo -1 --out ${CMAKE_CURRENT_BINARY_DIR}/never_report)
endif()
