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
  set_tests_properties(ui.screenshot ui.screenshot_bad_mission PROPERTIES LABELS ui
                       ENVIRONMENT "${VIZIR_UI_TEST_ENV}" TIMEOUT 120)
endif()
