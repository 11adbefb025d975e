# Included by the render ctest scripts (-DDIFF=vizir_image_diff): compares two PNGs.
# `vizir-cli render` frames of one state agree from run to run to rounding only (measured on
# a loaded machine: mean |difference| 0.004/255, no pixel beyond 48 levels; idle: identical
# bytes), so SAME allows that and no more; DIFFERENT asks for a visible change (half a second
# of the demo's motion at 160x90 changes 0.8 % of the pixels clearly).
function(vizir_compare_pictures a b expect)
  execute_process(COMMAND ${DIFF} ${a} ${b} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "mean_abs ([0-9.]+) fraction_over ([0-9.]+)")
    message(FATAL_ERROR "cannot compare ${a} and ${b}: ${out}")
  endif()
  set(mean ${CMAKE_MATCH_1})
  set(over ${CMAKE_MATCH_2})
  if(NOT out MATCHES "^size ([0-9]+x[0-9]+) ([0-9]+x[0-9]+)" OR NOT CMAKE_MATCH_1 STREQUAL CMAKE_MATCH_2)
    message(FATAL_ERROR "${a} and ${b} differ in size: ${out}")
  endif()
  if(expect STREQUAL "SAME" AND (over GREATER 0 OR mean GREATER 0.05))
    message(FATAL_ERROR "${a} and ${b} should be the same picture: ${out}")
  elseif(expect STREQUAL "DIFFERENT" AND NOT over GREATER 0.001)
    message(FATAL_ERROR "${a} and ${b} should differ: ${out}")
  endif()
endfunction()
