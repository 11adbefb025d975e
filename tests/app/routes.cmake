# vizir-cli guidance on the curve, area, stereo and multi-leg scenarios of tests/data/valid/, and
# vizir-cli represent on the demo mission: exit 0, the output file exists with rows of the
# routes and of the slews (route -1) between them, in time order; with -DREADBACK=scenario the
# values are checked by readback/readback.py (boresight on the target, v and w against the
# differences of r and q).
#   Script mode: cmake -DCMD=<cli> "-DARGS=..." -DOUT=<file> -DEXPECT=<regex> [-DPY=python3
#   -DREADBACK=<scenario>] -P routes.cmake
if(CMAKE_SCRIPT_MODE_FILE)
  file(REMOVE ${OUT})
  execute_process(COMMAND ${CMD} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "exit status ${rc}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  file(READ ${OUT} content)
  foreach(re ${EXPECT})
    if(NOT content MATCHES "${re}")
      message(FATAL_ERROR "${OUT} does not match '${re}'")
    endif()
  endforeach()
  if(DEFINED CSV)
    # t_s must not decrease from one row to the next.
    file(STRINGS ${OUT} rows)
    list(REMOVE_AT rows 0)
    set(prev -1e300)
    foreach(row ${rows})
      string(REGEX MATCH "^[^,]+" t "${row}")
      if(t LESS prev)
        message(FATAL_ERROR "rows out of time order: ${t} after ${prev}")
      endif()
      set(prev ${t})
    endforeach()
  endif()
  if(DEFINED READBACK)
    execute_process(COMMAND ${PY} ${CMAKE_CURRENT_LIST_DIR}/readback/readback.py guidance ${OUT} ${READBACK}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${out}")
    endif()
    message(STATUS "${out}")
  endif()
  message(STATUS "ok")
  return()
endif()

foreach(scenario curve area stereo orthodromic_legs)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/guidance_${scenario}.csv)
  add_test(NAME cli_guidance_${scenario}
           COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI}
                   "-DARGS=guidance;${VIZIR_TEST_DATA}/valid/${scenario}.json;--out;${out};--step;0.5"
                   -DOUT=${out} "-DEXPECT=\n[0-9.e+]+,0,;\n[0-9.e+]+,-1," -DCSV=1
                   -DPY=${VIZIR_PYTHON3} -DREADBACK=${VIZIR_TEST_DATA}/valid/${scenario}.json
                   -P ${CMAKE_CURRENT_LIST_FILE})
  set_tests_properties(cli_guidance_${scenario} PROPERTIES LABELS cli)
endforeach()

set(out ${CMAKE_CURRENT_BINARY_DIR}/fit_demo.json)
add_test(NAME cli_represent_demo
         COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI}
                 "-DARGS=represent;${PROJECT_SOURCE_DIR}/resources/missions/demo.json;--interval-s;20;--out;${out}"
                 -DOUT=${out} "-DEXPECT=\"max_angle_error_arcsec\";\"max_rate_error_deg_s\";\"coefficients\""
                 -P ${CMAKE_CURRENT_LIST_FILE})
set_tests_properties(cli_represent_demo PROPERTIES LABELS cli)
vizir_cli_expect(cli_represent_bad_interval 2 "--interval-s" represent
                 ${PROJECT_SOURCE_DIR}/resources/missions/demo.json --interval-s -3)
