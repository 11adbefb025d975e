# cmake -DVIZIR_CLI=... -DMISSION=... -DWORK=... -P render_repeat.cmake
# `vizir-cli render` is reproducible: the same command twice writes the same frames, to rounding
# (scripts/same_picture.cmake: identical bytes on an idle machine, a few pixels one level apart
# under load; the renderer waits for the Earth's images before its first frame).
# Included by tests/app/CMakeLists.txt it defines nothing.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  return()
endif()
file(REMOVE_RECURSE ${WORK})
foreach(run a b)
  execute_process(COMMAND ${VIZIR_CLI} render ${MISSION} --from 565 --to 565.1 --fps 10
                          --size 200x120 --out ${WORK}/${run} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "render exited ${rc}: ${err}")
  endif()
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/scripts/same_picture.cmake)
foreach(frame frame_00000.png frame_00001.png)
  vizir_compare_pictures(${WORK}/a/${frame} ${WORK}/b/${frame} SAME)
endforeach()
