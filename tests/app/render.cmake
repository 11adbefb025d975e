# vizir-cli render: frames written headless through osmesa; bad options exit 2 with nothing written.
if(TARGET vizir_render)
  set(VIZIR_DEMO ${PROJECT_SOURCE_DIR}/resources/missions/demo.json)
  add_test(NAME cli.render.frames
           COMMAND ${CMAKE_COMMAND} -DVIZIR_CLI=${VIZIR_CLI} -DMISSION=${VIZIR_DEMO}
                   -DDIFF=$<TARGET_FILE:vizir_image_diff>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/render_frames -P
                   ${CMAKE_CURRENT_LIST_DIR}/render_frames.cmake)
  add_test(NAME cli.render.reproducible
           COMMAND ${CMAKE_COMMAND} -DVIZIR_CLI=${VIZIR_CLI} -DMISSION=${VIZIR_DEMO}
                   -DDIFF=$<TARGET_FILE:vizir_image_diff>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/render_repeat -P
                   ${CMAKE_CURRENT_LIST_DIR}/render_repeat.cmake)
  set_tests_properties(cli.render.reproducible PROPERTIES LABELS render TIMEOUT 120)
  add_test(NAME cli.render.bad_size
           COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI} -DEXPECT_RC=2
                   "-DEXPECT_STDERR=--size '12x7': expected WxH"
                   "-DARGS=render;${VIZIR_DEMO};--size;12x7;--out;${CMAKE_CURRENT_BINARY_DIR}/render_bad"
                   -P ${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake)
  find_program(VIZIR_FFMPEG ffmpeg)
  if(NOT VIZIR_FFMPEG)  # without ffmpeg, --video is refused up front, nothing is written
    add_test(NAME cli.render.video_without_ffmpeg
             COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI} -DEXPECT_RC=2
                     "-DEXPECT_STDERR=ffmpeg is not installed"
                     "-DARGS=render;${VIZIR_DEMO};--from;560;--to;560;--video;x.mp4;--out;${CMAKE_CURRENT_BINARY_DIR}/render_novideo"
                     -P ${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake)
    set_tests_properties(cli.render.video_without_ffmpeg PROPERTIES LABELS render)
  else()  # with ffmpeg (scripts/setup.sh installs it), the video has every frame
    find_program(VIZIR_FFPROBE ffprobe REQUIRED)
    add_test(NAME cli.render.video
             COMMAND ${CMAKE_COMMAND} -DVIZIR_CLI=${VIZIR_CLI} -DMISSION=${VIZIR_DEMO}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/render_video -DFFPROBE=${VIZIR_FFPROBE}
                     -P ${CMAKE_CURRENT_LIST_DIR}/render_video.cmake)
    set_tests_properties(cli.render.video PROPERTIES LABELS render TIMEOUT 120)
  endif()
  set_tests_properties(cli.render.frames cli.render.bad_size PROPERTIES LABELS render TIMEOUT 300)
endif()
