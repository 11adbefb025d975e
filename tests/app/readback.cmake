# Independent read-back of the CLI's outputs (readback/readback.py, Python's standard library
# only): doc/formats.md's column names and keys, KVN structure, and values recomputed by another
# route (boresight ground points, rates from quaternions, the fit's polynomials evaluated, the
# CCSDS files against the CSV). python3 comes with scripts/setup.sh.
set(VIZIR_READBACK_MODES guidance represent imv-map summary oem aem replay czml kml)
if(VIZIR_GUI)
  list(APPEND VIZIR_READBACK_MODES report)  # vizir-cli report runs the window's program
endif()
foreach(mode IN LISTS VIZIR_READBACK_MODES)
  add_test(NAME cli.readback.${mode}
           COMMAND ${CMAKE_COMMAND} -DCLI=${VIZIR_CLI} -DPY=${VIZIR_PYTHON3} -DMODE=${mode}
                   -DDEMO=${PROJECT_SOURCE_DIR}/resources/missions/demo.json
                   -DFIG5=${VIZIR_TEST_DATA}/valid/seed002_fig5.json
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/readback_${mode}
                   -P ${CMAKE_CURRENT_LIST_DIR}/readback/run.cmake)
  set_tests_properties(cli.readback.${mode} PROPERTIES LABELS cli TIMEOUT 300)
endforeach()
