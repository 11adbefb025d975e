# ctest driver (doc/rendering.md §7): the same time and camera rendered by the 3D view in the window
# under Xvfb (xcb, Mesa's GLX) and headless through the project's osmesa platform, then by the
# batch export `vizir-cli render` at the 3D view's image size: the three pictures agree within
# a small tolerance (mean |difference| over RGB and the share of pixels beyond 48 per channel).
# -DVIZIR=... -DVIZIR_CLI=... -DDIFF=vizir_image_diff -DMISSION=demo.json -DPLUGINS=<build>/plugins/platforms
# -DWORK=dir. The ctest skips (exit 77) without xvfb-run before this script runs.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(common ${MISSION} --at-time 565 --size 1280x800 --screenshot-3d)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE so ERROR_VARIABLE se
                  TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} exited with '${rc}'\nstdout: ${so}\nstderr: ${se}")
  endif()
  set(out "${so}" PARENT_SCOPE)
endfunction()

include(${CMAKE_CURRENT_LIST_DIR}/png_size.cmake)

# Compares two PNGs; fails beyond max_mean (0..255) or max_fraction of differing pixels.
function(compare what a b max_mean max_fraction)
  run("vizir_image_diff" ${DIFF} ${a} ${b} 48)
  if(NOT out MATCHES "mean_abs ([0-9.]+) fraction_over ([0-9.]+)")
    message(FATAL_ERROR "vizir_image_diff: ${out}")
  endif()
  set(mean ${CMAKE_MATCH_1})
  set(frac ${CMAKE_MATCH_2})
  message(STATUS "${what}: mean |difference| ${mean} / 255, ${frac} of the pixels beyond 48")
  if(NOT out MATCHES "size ([0-9]+x[0-9]+) ([0-9]+x[0-9]+)" OR NOT CMAKE_MATCH_1 STREQUAL CMAKE_MATCH_2)
    message(FATAL_ERROR "${what}: sizes differ: ${out}")
  endif()
  if(mean GREATER ${max_mean} OR frac GREATER ${max_fraction})
    message(FATAL_ERROR "${what}: beyond the tolerance (mean ${max_mean}, fraction ${max_fraction})")
  endif()
endfunction()

set(window ${WORK}/window_xvfb.png)
run("vizir under xvfb-run (xcb)"
    ${CMAKE_COMMAND} -E env --unset=QT_QPA_PLATFORM_PLUGIN_PATH QT_QPA_PLATFORM=xcb
    xvfb-run -a -s "-screen 0 1920x1200x24" ${VIZIR} ${common} ${window})
set(headless ${WORK}/window_osmesa.png)
run("vizir on osmesa" ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=osmesa
    QT_QPA_PLATFORM_PLUGIN_PATH=${PLUGINS} ${VIZIR} ${common} ${headless})
png_size(${window} w h)
png_size(${headless} w2 h2)
message(STATUS "3D view image ${w}x${h} (xcb), ${w2}x${h2} (osmesa)")
if(w LESS 200 OR h LESS 150)
  message(FATAL_ERROR "the 3D view's image is only ${w}x${h}")
endif()
compare("window xcb vs osmesa" ${window} ${headless} 0.5 0.001)

# The batch export of the same frame at the 3D view's size: `vizir-cli render` (osmesa).
run("vizir-cli render" ${CMAKE_COMMAND} -E env --unset=QT_QPA_PLATFORM ${VIZIR_CLI} render
    ${MISSION} --from 565 --to 565 --size ${w}x${h} --out ${WORK}/frames)
compare("window xcb vs vizir-cli render" ${window} ${WORK}/frames/frame_00000.png 1.0 0.002)

# Between two routes (650 s, a slew): the window shows the slew the CLI plans, not a nadir pose.
run("vizir on osmesa at 650 s" ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=osmesa
    QT_QPA_PLATFORM_PLUGIN_PATH=${PLUGINS} ${VIZIR} ${MISSION} --at-time 650 --size 1280x800
    --screenshot-3d ${WORK}/slew_window.png)
run("vizir-cli render at 650 s" ${CMAKE_COMMAND} -E env --unset=QT_QPA_PLATFORM ${VIZIR_CLI} render
    ${MISSION} --from 650 --to 650 --size ${w}x${h} --out ${WORK}/slew_frames)
compare("slew: window vs vizir-cli render" ${WORK}/slew_window.png ${WORK}/slew_frames/frame_00000.png 1.0 0.002)

# A route of several stretches (the second look of a stereo pair, 1119 s): guided in the window
# as in the batch export, not the nadir pose.
get_filename_component(data ${MISSION} DIRECTORY)
set(stereo ${data}/../../tests/data/valid/stereo.json)
run("vizir on osmesa, stereo" ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=osmesa
    QT_QPA_PLATFORM_PLUGIN_PATH=${PLUGINS} ${VIZIR} ${stereo} --at-time 1119 --size 1280x800
    --screenshot-3d ${WORK}/stereo_window.png)
png_size(${WORK}/stereo_window.png sw sh)
run("vizir-cli render, stereo" ${CMAKE_COMMAND} -E env --unset=QT_QPA_PLATFORM ${VIZIR_CLI} render
    ${stereo} --from 1119 --to 1119 --size ${sw}x${sh} --out ${WORK}/stereo_frames)
compare("second stereo look: window vs vizir-cli render" ${WORK}/stereo_window.png
        ${WORK}/stereo_frames/frame_00000.png 1.0 0.002)
