# cmake -P helper: a Monte Carlo study run whole and in three shards merged by mc-merge must give
# byte-identical per-run CSV and percentiles JSON.
#   cmake -DCLI=<vizir-cli> -DSCENARIO=<json> -DWORK=<dir> -P mc_merge_check.cmake
# Included (not run with -P) by tests/app/CMakeLists.txt, it defines nothing.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  return()
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(common simulate ${SCENARIO} --route 1 --monte-carlo 7 --seed 11)
execute_process(COMMAND ${CLI} ${common} --out ${WORK}/all.csv --summary ${WORK}/all.json RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "whole study: exit ${rc}")
endif()
foreach(i 0 1 2)
  execute_process(COMMAND ${CLI} ${common} --shard ${i}/3 --threads 1 --out ${WORK}/shard${i}.csv
                          --summary ${WORK}/shard${i}.json RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "shard ${i}: exit ${rc}")
  endif()
endforeach()
execute_process(COMMAND ${CLI} mc-merge ${WORK}/shard2.csv ${WORK}/shard0.csv ${WORK}/shard1.csv
                        --out ${WORK}/merged.csv --summary ${WORK}/merged.json RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mc-merge: exit ${rc}")
endif()
foreach(ext csv json)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/all.${ext} ${WORK}/merged.${ext} RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "merged.${ext} differs from the whole study's all.${ext}")
  endif()
endforeach()
message(STATUS "ok: merged shards equal the whole study")
