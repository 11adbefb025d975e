# Tests of the command-line tools through ctest: exit codes, messages, output files.
# Each tests/app/*.cmake file adds its own tests; they get VIZIR_CLI and data paths.
set(VIZIR_CLI $<TARGET_FILE:vizir-cli>)
set(VIZIR_TEST_DATA ${PROJECT_SOURCE_DIR}/tests/data)
find_program(VIZIR_PYTHON3 python3 REQUIRED)  # readback/readback.py (scripts/setup.sh installs it)
file(GLOB VIZIR_CLI_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${VIZIR_CLI_TEST_FILES})
  include(${f})
endforeach()

# Last: every test above draws text with the suite's fonts (tests/fonts/test_fonts.cmake).
vizir_use_test_fonts()
