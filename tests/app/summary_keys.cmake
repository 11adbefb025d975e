# cmake -P helper: summary.json has every key doc/formats.md §4.4 requires, each a number.
#   cmake -DFILE=summary.json -P summary_keys.cmake
# Included (not run with -P) by tests/app/CMakeLists.txt, it defines nothing.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  return()
endif()
file(READ ${FILE} json)
foreach(key max_pointing_error_m max_imv_long_error_mm_s max_imv_trans_error_mm_s
            max_attitude_error_arcsec bound_attitude_error_arcsec max_rate_error_deg_s
            bound_rate_error_deg_s saturated_fraction max_curvature_1_m curvature_limit_1_m
            estimate_pointing_error_m estimate_imv_long_error_mm_s estimate_imv_trans_error_mm_s)
  string(JSON type ERROR_VARIABLE err TYPE "${json}" ${key})
  if(err OR NOT type STREQUAL "NUMBER")
    message(FATAL_ERROR "${FILE}: key ${key} missing or not a number (${err})")
  endif()
endforeach()
# -DNO_BOUND_CHECK=1: a whole-mission run, whose routes after a slew start from the slew's
# tracking error, not from the aligned start the 000 §3.3 bound assumes.
if(NO_BOUND_CHECK)
  message(STATUS "ok: summary keys")
  return()
endif()
string(JSON max GET "${json}" max_attitude_error_arcsec)
string(JSON bound GET "${json}" bound_attitude_error_arcsec)
if(max GREATER bound)
  message(FATAL_ERROR "max_attitude_error_arcsec ${max} above its bound ${bound}")
endif()
message(STATUS "ok: summary keys")
