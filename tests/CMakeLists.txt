find_package(GTest REQUIRED)
include(GoogleTest)

# Unit and property tests of core/: every tests/core/**/*.cpp goes into one executable.
file(GLOB_RECURSE VIZIR_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(vizir_core_tests ${VIZIR_CORE_TEST_SOURCES})
target_link_libraries(vizir_core_tests PRIVATE vizir_core GTest::gtest GTest::gtest_main)
target_compile_definitions(vizir_core_tests PRIVATE
  VIZIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VIZIR_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
# SGP4's verification set and Vallado's reference output, as Debian's python3-sgp4 installs them
# (scripts/setup.sh); tests/core/orbit/sgp4_test.cpp reads them there.
file(GLOB VIZIR_SGP4_HINTS /usr/lib/python3/dist-packages/sgp4 /usr/lib/python3*/site-packages/sgp4)
find_path(VIZIR_SGP4_DATA_DIR SGP4-VER.TLE PATHS ${VIZIR_SGP4_HINTS} NO_DEFAULT_PATH)
if(VIZIR_SGP4_DATA_DIR)
  target_compile_definitions(vizir_core_tests PRIVATE VIZIR_SGP4_DATA_DIR="${VIZIR_SGP4_DATA_DIR}")
endif()
find_package(rapidcheck QUIET)
if(rapidcheck_FOUND)
  target_link_libraries(vizir_core_tests PRIVATE rapidcheck)
  target_compile_definitions(vizir_core_tests PRIVATE VIZIR_HAVE_RAPIDCHECK=1)
endif()
gtest_discover_tests(vizir_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Tests that draw text use the suite's own fonts: vizir_use_test_fonts() (tests/fonts).
if(VIZIR_GUI)
  include(fonts/test_fonts.cmake)
  find_program(VIZIR_PYTHON3 python3 REQUIRED)
  add_test(NAME fonts.everywhere
           COMMAND ${VIZIR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/fonts/fonts_everywhere.py
                   ${CMAKE_CTEST_COMMAND} ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/tests/fonts/fonts.conf)
  set_tests_properties(fonts.everywhere PROPERTIES LABELS ui)
  vizir_use_test_fonts()
else()
  function(vizir_use_test_fonts)
  endfunction()
endif()

add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(docs)
add_subdirectory(fuzz)
add_subdirectory(cluster)
add_subdirectory(layers)
if(VIZIR_GUI)
  add_subdirectory(ui)
  add_subdirectory(render)
endif()
