# Rendering tests (gtest): the osmesa platform, the scene, pixel checks and render regression
# against tests/data/render/. Run headless through the project's osmesa plugin.
file(GLOB VIZIR_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_executable(vizir_render_tests ${VIZIR_RENDER_TEST_SOURCES}
               ${PROJECT_SOURCE_DIR}/tests/ui/image_compare.cpp)
target_link_libraries(vizir_render_tests PRIVATE vizir_render Qt6::Widgets Qt6::OpenGL
                      GTest::gtest)
target_compile_definitions(vizir_render_tests PRIVATE VIZIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(vizir_render_tests qosmesa)
set(VIZIR_OSMESA_ENV QT_QPA_PLATFORM_PLUGIN_PATH=${CMAKE_BINARY_DIR}/plugins/platforms
    QT_QPA_PLATFORM=osmesa)
add_test(NAME render.osmesa COMMAND vizir_render_tests --gtest_filter=-*Xvfb*)
set_tests_properties(render.osmesa PROPERTIES LABELS render ENVIRONMENT "${VIZIR_OSMESA_ENV}"
                     TIMEOUT 300)

# Last: every test above draws text with the suite's fonts (tests/fonts/test_fonts.cmake).
vizir_use_test_fonts()
