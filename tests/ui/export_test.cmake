# `vizir M.json --export DIR` writes the window's own computation, byte for byte what
# `vizir-cli guidance --out` and `vizir-cli simulate --step 0.5 --summary` write (the window's
# simulation step; guidance at the CLI's default 0.1 s). Run on MISSION as it is and with its
# routes in reverse file order (the index stays the file's, the rows follow the start times).
# Inputs: VIZIR, VIZIR_CLI, MISSION, WORK.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${MISSION} text)
string(JSON n LENGTH "${text}" routes)
math(EXPR last "${n} - 1")
set(reversed "${text}")
foreach(i RANGE ${last})
  math(EXPR j "${last} - ${i}")
  string(JSON r GET "${text}" routes ${j})
  string(JSON reversed SET "${reversed}" routes ${i} "${r}")
endforeach()
file(WRITE ${WORK}/reversed.json "${reversed}")

foreach(m ${MISSION} ${WORK}/reversed.json)
  get_filename_component(name ${m} NAME_WE)
  set(dir ${WORK}/${name})
  file(MAKE_DIRECTORY ${dir}/window ${dir}/cli)
  execute_process(COMMAND ${VIZIR} ${m} --export ${dir}/window RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "vizir --export ${m}: exit ${rc}: ${err}")
  endif()
  execute_process(COMMAND ${VIZIR_CLI} guidance ${m} --out ${dir}/cli/guidance.csv RESULT_VARIABLE rc1 ERROR_VARIABLE err1)
  execute_process(COMMAND ${VIZIR_CLI} simulate ${m} --step 0.5 --out ${dir}/cli/sim.csv
                          --summary ${dir}/cli/summary.json RESULT_VARIABLE rc2 ERROR_VARIABLE err2)
  if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0)
    message(FATAL_ERROR "vizir-cli on ${m}: ${rc1} ${err1} / ${rc2} ${err2}")
  endif()
  foreach(f guidance.csv sim.csv summary.json)
    file(SIZE ${dir}/window/${f} size)
    if(size LESS 200)
      message(FATAL_ERROR "${dir}/window/${f}: ${size} bytes, expected the mission's rows")
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${dir}/window/${f} ${dir}/cli/${f} RESULT_VARIABLE diff)
    if(NOT diff EQUAL 0)
      message(FATAL_ERROR "${name}: the window's ${f} differs from the command line's")
    endif()
  endforeach()
endforeach()

# The reversed file computes the same stretches: the same rows with the routes renumbered, so
# the same number of lines.
file(STRINGS ${WORK}/demo/window/sim.csv a)
file(STRINGS ${WORK}/reversed/window/sim.csv b)
list(LENGTH a na)
list(LENGTH b nb)
if(NOT na EQUAL nb)
  message(FATAL_ERROR "reversed routes: ${nb} sim.csv lines, the file's order ${na}")
endif()
message(STATUS "export equals the command line's files (${na} sim.csv lines)")
