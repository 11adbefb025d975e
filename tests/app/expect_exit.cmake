# cmake -P helper for CLI tests: runs a command and checks its exit status EXACTLY (ctest's
# WILL_FAIL only knows "non-zero") and regexes on stderr and stdout.
#   cmake -DCMD=<exe> "-DARGS=a;b" -DEXPECT_RC=2 [-DEXPECT_STDERR=regex] [-DEXPECT_STDOUT=regex]
#         [-DREQUIRE=path] -P expect_exit.cmake
# REQUIRE: data the test needs from outside the repository (../shared); when it is absent the
# script prints "VIZIR_SKIP: ..." (tests set SKIP_REGULAR_EXPRESSION "VIZIR_SKIP:") and passes.
# Every argument naming a file "never*" (by convention, an output a failing command must not
# write) is removed before the run and must not exist after it, nor a temporary beside it.
# With -DTEST_NAME=<test> each such name gets the test's name in it (never.csv becomes
# never_<test>.csv), so that tests running in parallel in one folder never see each other's
# live temporaries.
# tests/app/CMakeLists.txt include()s every tests/app/*.cmake to define tests; included (not
# run with -P) this file defines nothing.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  return()
endif()

if(DEFINED REQUIRE AND NOT EXISTS "${REQUIRE}")
  message(STATUS "VIZIR_SKIP: ${REQUIRE} is absent")
  return()
endif()

set(never "")
set(args "")
foreach(a IN LISTS ARGS)
  get_filename_component(name "${a}" NAME)
  if(name MATCHES "^never")
    if(DEFINED TEST_NAME)
      get_filename_component(dir "${a}" DIRECTORY)
      string(REGEX REPLACE "^never" "never_${TEST_NAME}" name "${name}")
      if(dir STREQUAL "")
        set(a "${name}")
      else()
        set(a "${dir}/${name}")
      endif()
    endif()
    list(APPEND never "${a}")
    file(REMOVE "${a}")
  endif()
  list(APPEND args "${a}")
endforeach()
execute_process(COMMAND ${CMD} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(report "command: ${CMD} ${args}\nexit status: ${rc}\nstdout:\n${out}\nstderr:\n${err}")
foreach(f IN LISTS never)
  file(GLOB left "${f}" "${f}.tmp*" "${f}.*.tmp*")
  if(left)
    message(FATAL_ERROR "written although the command failed: ${left}\n${report}")
  endif()
endforeach()
if(NOT "${rc}" STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "expected exit status ${EXPECT_RC}\n${report}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}'\n${report}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}'\n${report}")
endif()
message(STATUS "ok: exit ${rc}")
