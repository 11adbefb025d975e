# The test suite's own fonts: every test that draws text (ui.*, render.*, the
# CLI's picture commands) sees only the files of fonts-dejavu-core, the font package
# scripts/setup.sh installs, through FONTCONFIG_FILE pointing at a configuration without the
# machine's folders or settings. Other installed fonts then change nothing (ctest
# ui.test_fonts_test checks what Qt finds). Included from tests/CMakeLists.txt.
set(VIZIR_TEST_FONT_FILES DejaVuSans.ttf DejaVuSans-Bold.ttf DejaVuSansMono.ttf
    DejaVuSansMono-Bold.ttf DejaVuSerif.ttf DejaVuSerif-Bold.ttf)
set(VIZIR_TEST_FONT_DIR ${CMAKE_BINARY_DIR}/tests/fonts/files)
set(VIZIR_TEST_FONT_CACHE ${CMAKE_BINARY_DIR}/tests/fonts/cache)
file(REMOVE_RECURSE ${VIZIR_TEST_FONT_DIR})
file(MAKE_DIRECTORY ${VIZIR_TEST_FONT_DIR} ${VIZIR_TEST_FONT_CACHE})
foreach(font ${VIZIR_TEST_FONT_FILES})
  unset(VIZIR_FONT_PATH CACHE)
  find_file(VIZIR_FONT_PATH ${font} PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH)
  if(NOT VIZIR_FONT_PATH)
    message(FATAL_ERROR "${font} not found: install fonts-dejavu-core (bash scripts/setup.sh)")
  endif()
  file(CREATE_LINK ${VIZIR_FONT_PATH} ${VIZIR_TEST_FONT_DIR}/${font} SYMBOLIC)
endforeach()
unset(VIZIR_FONT_PATH CACHE)
configure_file(${CMAKE_CURRENT_LIST_DIR}/fonts.conf.in ${CMAKE_BINARY_DIR}/tests/fonts/fonts.conf @ONLY)
set(VIZIR_TEST_FONT_ENV FONTCONFIG_FILE=${CMAKE_BINARY_DIR}/tests/fonts/fonts.conf
    VIZIR_TEST_FONT_FILES=${VIZIR_TEST_FONT_DIR})

# Adds the font environment to every test defined so far in the calling directory: call it
# last in a directory's CMakeLists.txt (after any set_tests_properties(... ENVIRONMENT ...)).
function(vizir_use_test_fonts)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS tests)
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT ${VIZIR_TEST_FONT_ENV})
  endforeach()
endfunction()
