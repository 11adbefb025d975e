# GUI tests: one QtTest executable and one ctest per tests/ui/*_test.cpp, run on the offscreen
# platform with the user's settings and data redirected into the build tree. screenshot_*.cmake
# drive the real `vizir` executable.
set(VIZIR_UI_TEST_HOME ${CMAKE_CURRENT_BINARY_DIR}/home)
set(VIZIR_UI_TEST_ENV QT_QPA_PLATFORM=offscreen XDG_CONFIG_HOME=${VIZIR_UI_TEST_HOME}/config
    XDG_DATA_HOME=${VIZIR_UI_TEST_HOME}/data XDG_RUNTIME_DIR=${VIZIR_UI_TEST_HOME}/runtime)
file(MAKE_DIRECTORY ${VIZIR_UI_TEST_HOME}/runtime)

file(GLOB VIZIR_UI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${VIZIR_UI_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(ui_${name} ${src} ui_test_support.cpp ui_test_support.hpp image_compare.cpp
                 image_compare.hpp)
  target_link_libraries(ui_${name} PRIVATE vizir_ui Qt6::Test)
  target_compile_definitions(ui_${name} PRIVATE VIZIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ui.${name} COMMAND ui_${name})
  set_tests_properties(ui.${name} PROPERTIES LABELS ui ENVIRONMENT "${VIZIR_UI_TEST_ENV}"
                       TIMEOUT 120)
endforeach()

# The planner's day compares the window's export with vizir-cli's files.
if(TARGET vizir-cli)
  add_dependencies(ui_planner_day_test vizir-cli)
  target_compile_definitions(ui_planner_day_test PRIVATE VIZIR_CLI="$<TARGET_FILE:vizir-cli>")
endif()

# The 3D view needs OpenGL: its test runs on the project's osmesa platform; its placeholder
# case runs again on offscreen (no OpenGL).
list(TRANSFORM VIZIR_UI_TEST_ENV REPLACE "^QT_QPA_PLATFORM=offscreen$" "QT_QPA_PLATFORM=osmesa"
     OUTPUT_VARIABLE VIZIR_UI_TEST_ENV_OSMESA)
list(APPEND VIZIR_UI_TEST_ENV_OSMESA QT_QPA_PLATFORM_PLUGIN_PATH=${CMAKE_BINARY_DIR}/plugins/platforms)
add_dependencies(ui_scene_view_test qosmesa)
set_tests_properties(ui.scene_view_test PROPERTIES ENVIRONMENT "${VIZIR_UI_TEST_ENV_OSMESA}")
add_test(NAME ui.scene_view_offscreen COMMAND ui_scene_view_test placeholderWithoutOpenGl)
set_tests_properties(ui.scene_view_offscreen PROPERTIES LABELS ui ENVIRONMENT "${VIZIR_UI_TEST_ENV}"
                     TIMEOUT 120)
# map_frame_cli_test runs vizir-cli map-frame and compares with the painter in-process.
if(TARGET vizir-cli)
  target_compile_definitions(ui_map_frame_cli_test PRIVATE VIZIR_CLI="$<TARGET_FILE:vizir-cli>")
  add_dependencies(ui_map_frame_cli_test vizir-cli)
endif()

# Comparing two PNGs from a ctest script: prints the mean |difference| and the share of pixels
# beyond a channel threshold (image_compare.hpp).
add_executable(vizir_image_diff image_diff_main.cpp image_compare.cpp image_compare.hpp)
target_include_directories(vizir_image_diff PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(vizir_image_diff PRIVATE Qt6::Gui)

if(TARGET vizir)
  set(VIZIR_DEMO_MISSION ${PROJECT_SOURCE_DIR}/resources/missions/demo.json)
  add_test(NAME ui.screenshot
           COMMAND ${CMAKE_COMMAND} -DVIZIR=$<TARGET_FILE:vizir> -DMISSION=${VIZIR_DEMO_MISSION}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/screenshot -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.cmake)
  add_test(NAME ui.screenshot_bad_mission
           COMMAND ${CMAKE_COMMAND} -DVIZIR=$<TARGET_FILE:vizir>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/screenshot_bad -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_bad_mission_test.cmake)
  add_test(NAME ui.export_equals_cli
           COMMAND ${CMAKE_COMMAND} -DVIZIR=$<TARGET_FILE:vizir> -DVIZIR_CLI=$<TARGET_FILE:vizir-cli>
                   -DMISSION=${VIZIR_DEMO_MISSION} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/export -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/export_test.cmake)
  set_tests_properties(ui.screenshot ui.screenshot_bad_mission ui.export_equals_cli PROPERTIES LABELS ui
                       ENVIRONMENT "${VIZIR_UI_TEST_ENV}" TIMEOUT 120)

  # The main window's screenshot on a real X server (Xvfb, xcb) and on the
  # osmesa platform. The 3D view's frame under Xvfb, on osmesa and from `vizir-cli
  # render` agree (window_vs_headless_test.cmake). Skipped (77) only without xvfb-run.
  set(VIZIR_XVFB_RUN "xvfb-run|-a|-s|-screen 0 1920x1200x24")
  add_test(NAME ui.screenshot_osmesa
           COMMAND ${CMAKE_COMMAND} -DVIZIR=$<TARGET_FILE:vizir> -DMISSION=${VIZIR_DEMO_MISSION}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/screenshot_osmesa
                   "-DRUN_ENV=QT_QPA_PLATFORM=osmesa|QT_QPA_PLATFORM_PLUGIN_PATH=${CMAKE_BINARY_DIR}/plugins/platforms"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.cmake)
  add_test(NAME ui.screenshot_xvfb
           COMMAND sh -c "command -v xvfb-run >/dev/null || exit 77; exec \"$0\" \"$@\""
                   ${CMAKE_COMMAND} -DVIZIR=$<TARGET_FILE:vizir> -DMISSION=${VIZIR_DEMO_MISSION}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/screenshot_xvfb
                   "-DRUN_ENV=--unset=QT_QPA_PLATFORM_PLUGIN_PATH|QT_QPA_PLATFORM=xcb"
                   "-DLAUNCHER=${VIZIR_XVFB_RUN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.cmake)
  add_test(NAME ui.window_vs_headless_3d
           COMMAND sh -c "command -v xvfb-run >/dev/null || exit 77; exec \"$0\" \"$@\""
                   ${CMAKE_COMMAND} -DVIZIR=$<TARGET_FILE:vizir> -DVIZIR_CLI=$<TARGET_FILE:vizir-cli>
                   -DDIFF=$<TARGET_FILE:vizir_image_diff> -DMISSION=${VIZIR_DEMO_MISSION}
                   -DPLUGINS=${CMAKE_BINARY_DIR}/plugins/platforms
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/window_vs_headless -P
                   ${CMAKE_CURRENT_SOURCE_DIR}/window_vs_headless_test.cmake)
  set_tests_properties(ui.screenshot_osmesa ui.screenshot_xvfb ui.window_vs_headless_3d PROPERTIES
                       LABELS ui ENVIRONMENT "${VIZIR_UI_TEST_ENV}" TIMEOUT 240 SKIP_RETURN_CODE 77)
endif()

# Last: every test above draws text with the suite's fonts (tests/fonts/test_fonts.cmake).
vizir_use_test_fonts()
