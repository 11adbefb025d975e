# Law optimal on the area and stereo scenarios of tests/data/valid/ (a regression: check accepted
# it, guidance threw "not implemented"): guidance exits 0, and against the same route with law
# route_following the rows are at the same times on the same stretches (strips, looks, slews),
# every route row has the same target (the yaw turns about the boresight), the yaw differs on
# route rows (the law acts) and the smear is a number. The residuals' comparison sample by
# sample is tests/core/guidance/optimal_area_stereo_test.cpp.
#   Script mode: cmake -DOPT=opt.csv -DRF=rf.csv -P optimal_routes.cmake
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_policy(SET CMP0007 NEW)  # empty fields (NaN) are list elements
  file(STRINGS ${OPT} opt)
  file(STRINGS ${RF} rf)
  list(LENGTH opt n)
  list(LENGTH rf n_rf)
  if(NOT n EQUAL n_rf OR n LESS 20)
    message(FATAL_ERROR "${OPT}: ${n} lines, ${RF}: ${n_rf}")
  endif()
  list(GET opt 0 header)
  string(REPLACE "," ";" header "${header}")
  foreach(c t_s route target_lat_deg target_lon_deg yaw_deg smear_max_px)
    list(FIND header ${c} col_${c})
  endforeach()
  set(route_rows 0)
  set(yawed 0)
  math(EXPR last "${n} - 1")
  foreach(i RANGE 1 ${last})
    list(GET opt ${i} a)
    list(GET rf ${i} b)
    string(REPLACE "," ";" a "${a}")
    string(REPLACE "," ";" b "${b}")
    foreach(c t_s route)
      list(GET a ${col_${c}} x)
      list(GET b ${col_${c}} y)
      if(NOT x EQUAL y)
        message(FATAL_ERROR "row ${i}: ${c} ${x} (optimal) vs ${y} (route_following)")
      endif()
    endforeach()
    list(GET a ${col_route} route)
    if(route LESS 0)
      continue()
    endif()
    math(EXPR route_rows "${route_rows} + 1")
    foreach(c target_lat_deg target_lon_deg)
      list(GET a ${col_${c}} x)
      list(GET b ${col_${c}} y)
      if(NOT x EQUAL y)
        message(FATAL_ERROR "row ${i}: ${c} ${x} (optimal) vs ${y} (route_following): the target moved")
      endif()
    endforeach()
    list(GET a ${col_yaw_deg} x)
    list(GET b ${col_yaw_deg} y)
    if(NOT x EQUAL y)
      math(EXPR yawed "${yawed} + 1")
    endif()
    list(GET a ${col_smear_max_px} s)
    if(NOT s GREATER 0)
      message(FATAL_ERROR "row ${i}: smear_max_px '${s}'")
    endif()
  endforeach()
  if(route_rows LESS 10 OR NOT yawed EQUAL route_rows)
    message(FATAL_ERROR "${route_rows} route rows, ${yawed} with the optimal yaw")
  endif()
  message(STATUS "ok: ${route_rows} route rows, same targets, the optimal yaw on each")
  return()
endif()

set(work ${CMAKE_CURRENT_BINARY_DIR}/optimal_routes)
file(MAKE_DIRECTORY ${work})
foreach(scenario area stereo)
  add_test(NAME cli_optimal_${scenario}_scenario
           COMMAND ${CMAKE_COMMAND} -DIN=${VIZIR_TEST_DATA}/valid/${scenario}.json
                   -DOUT=${work}/${scenario}_optimal.json "-DFROM=\"law\": \"route_following\""
                   "-DTO=\"law\": \"optimal\"" -P ${CMAKE_CURRENT_LIST_DIR}/scripts/replace_text.cmake)
  add_test(NAME cli_optimal_${scenario}_guidance
           COMMAND ${VIZIR_CLI} guidance ${work}/${scenario}_optimal.json --route 1 --step 0.5
                   --out ${work}/${scenario}_optimal.csv)
  add_test(NAME cli_optimal_${scenario}_reference
           COMMAND ${VIZIR_CLI} guidance ${VIZIR_TEST_DATA}/valid/${scenario}.json --route 1 --step 0.5
                   --out ${work}/${scenario}_route_following.csv)
  add_test(NAME cli_optimal_${scenario}_values
           COMMAND ${CMAKE_COMMAND} -DOPT=${work}/${scenario}_optimal.csv
                   -DRF=${work}/${scenario}_route_following.csv -P ${CMAKE_CURRENT_LIST_FILE})
  set_tests_properties(cli_optimal_${scenario}_scenario PROPERTIES LABELS cli
                       FIXTURES_SETUP cli_optimal_${scenario}_file)
  set_tests_properties(cli_optimal_${scenario}_guidance PROPERTIES LABELS cli
                       FIXTURES_REQUIRED cli_optimal_${scenario}_file FIXTURES_SETUP cli_optimal_${scenario}_csv)
  set_tests_properties(cli_optimal_${scenario}_reference PROPERTIES LABELS cli
                       FIXTURES_SETUP cli_optimal_${scenario}_csv)
  set_tests_properties(cli_optimal_${scenario}_values PROPERTIES LABELS cli
                       FIXTURES_REQUIRED cli_optimal_${scenario}_csv)
endforeach()
