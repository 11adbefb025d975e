# The architecture's checks: includes go one way through core's layers (core/layers.cmake),
# vizir-cli links no Widgets, and an installed core builds a consumer (tests/consumer).
include(${PROJECT_SOURCE_DIR}/core/layers.cmake)
set(VIZIR_LAYER_ARGS "")
foreach(layer IN LISTS VIZIR_CORE_LAYERS)
  string(REPLACE ";" "," dirs "${VIZIR_CORE_LAYER_${layer}}")
  list(APPEND VIZIR_LAYER_ARGS "${layer}=${dirs}")
endforeach()
find_program(VIZIR_PYTHON3 python3 REQUIRED)
set(VIZIR_CHECK_LAYERS ${VIZIR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py)

add_test(NAME layers.one_way COMMAND ${VIZIR_CHECK_LAYERS} ${PROJECT_SOURCE_DIR}/core ${VIZIR_LAYER_ARGS})
# The check itself, on small trees with one fault each: it must name the file and the rule.
add_test(NAME layers.detects_wrong_way
         COMMAND ${VIZIR_CHECK_LAYERS} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/wrong_way/core ${VIZIR_LAYER_ARGS})
set_tests_properties(layers.detects_wrong_way PROPERTIES PASS_REGULAR_EXPRESSION
  "core/earth/ellipsoid.hpp:3: wrong-way include of core/mission/mission.hpp: layer base \\(core/earth\\) includes the higher layer scenario")
add_test(NAME layers.detects_cycle
         COMMAND ${VIZIR_CHECK_LAYERS} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/cycle/core ${VIZIR_LAYER_ARGS})
set_tests_properties(layers.detects_cycle PROPERTIES PASS_REGULAR_EXPRESSION
  "include cycle within layer base: core/earth -> core/time \\(core/earth/sun.hpp:3\\), core/time -> core/earth")
set_tests_properties(layers.one_way layers.detects_wrong_way layers.detects_cycle PROPERTIES LABELS core)

if(TARGET vizir_render)
  add_test(NAME layers.cli_links_no_widgets
           COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:vizir-cli> -P ${CMAKE_CURRENT_SOURCE_DIR}/no_widgets.cmake)
  set_tests_properties(layers.cli_links_no_widgets PROPERTIES LABELS cli)
endif()

add_test(NAME layers.install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DCONSUMER_DIR=${PROJECT_SOURCE_DIR}/tests/consumer
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                 -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -DGENERATOR=${CMAKE_GENERATOR} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(layers.install_consumer PROPERTIES LABELS core)

vizir_use_test_fonts()
