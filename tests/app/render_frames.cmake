# cmake -P helper: `vizir-cli render` writes frame_00000.png and frame_00001.png (no temp files
# left), at the asked size, headless (QT_QPA_PLATFORM unset: the osmesa plugin is found by the
# executable itself); frame k is the picture of time from + k / fps: the same picture as a
# render of that time alone (scripts/same_picture.cmake), and the two differ.
# Included by tests/app/CMakeLists.txt it defines nothing.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  return()
endif()
file(REMOVE_RECURSE ${WORK})
set(ENV{QT_QPA_PLATFORM} "")
execute_process(COMMAND ${VIZIR_CLI} render ${MISSION} --from 720 --to 720.5 --fps 2 --size 160x90
                        --out ${WORK}/frames
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "render failed (${rc}): ${err}")
endif()
file(GLOB frames ${WORK}/frames/*)
list(LENGTH frames n)
if(NOT n EQUAL 2 OR NOT EXISTS ${WORK}/frames/frame_00001.png)
  message(FATAL_ERROR "expected frame_00000.png and frame_00001.png only, got ${frames}")
endif()
file(READ ${WORK}/frames/frame_00000.png header LIMIT 24 HEX)
# PNG signature, IHDR, width 160 (0xa0) and height 90 (0x5a)
if(NOT header MATCHES "^89504e470d0a1a0a0000000d49484452000000a00000005a$")
  message(FATAL_ERROR "not a 160x90 PNG: ${header}")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/scripts/same_picture.cmake)
foreach(k 0 1)
  set(t 720)
  if(k EQUAL 1)
    set(t 720.5)
  endif()
  execute_process(COMMAND ${VIZIR_CLI} render ${MISSION} --from ${t} --to ${t} --size 160x90
                          --out ${WORK}/alone_${k} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "render at ${t} failed (${rc}): ${err}")
  endif()
  vizir_compare_pictures(${WORK}/frames/frame_0000${k}.png ${WORK}/alone_${k}/frame_00000.png SAME)
endforeach()
vizir_compare_pictures(${WORK}/frames/frame_00000.png ${WORK}/frames/frame_00001.png DIFFERENT)
message(STATUS "ok: 2 frames, each the picture of its time")
