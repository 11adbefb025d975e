# cmake -DVIZIR_CLI=... -DMISSION=... -DWORK=... -DFFPROBE=... -P render_video.cmake
# `vizir-cli render --video`: the mp4 that ffmpeg encodes has every frame, at the frames' size.
# Included by tests/app/CMakeLists.txt it defines nothing.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  return()
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})  # an output in a missing folder is refused (README, Exit status)
execute_process(COMMAND ${VIZIR_CLI} render ${MISSION} --from 560 --to 561 --fps 10 --size 160x96
                        --out ${WORK}/frames --video ${WORK}/out.mp4
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "render --video exited ${rc}: ${err}")
endif()
if(EXISTS ${WORK}/out.mp4.tmp.mp4)
  message(FATAL_ERROR "the temporary video was left behind")
endif()
execute_process(COMMAND ${FFPROBE} -v error -count_frames -select_streams v:0
                        -show_entries stream=nb_read_frames,width,height -of csv=p=0 ${WORK}/out.mp4
                OUTPUT_VARIABLE probe RESULT_VARIABLE rc)
string(STRIP "${probe}" probe)
if(NOT rc EQUAL 0 OR NOT probe STREQUAL "160,96,11")
  message(FATAL_ERROR "ffprobe says '${probe}' (rc ${rc}), expected 160,96,11 (11 frames of 160x96)")
endif()
