# ctest driver: a malformed mission with --screenshot exits 2, says where on stderr (file and
# JSON path) and writes no PNG. Bad options exit 2 too. -DVIZIR=... -DWORK=dir
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(bad ${WORK}/bad.json)
file(WRITE ${bad} "{\"format\": \"vizir-scenario/1\", \"routes\": [{\"kind\": \"track\", \"start_s\": \"soon\"}]}\n")
set(out ${WORK}/out.png)

function(expect_exit2 what)
  execute_process(COMMAND ${VIZIR} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE so
                  ERROR_VARIABLE se TIMEOUT 60)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${what}: exit '${rc}', expected 2\nstderr: ${se}")
  endif()
  if(EXISTS ${out})
    message(FATAL_ERROR "${what}: ${out} was written")
  endif()
  set(stderr_text "${se}" PARENT_SCOPE)
endfunction()

expect_exit2("malformed mission" ${bad} --screenshot ${out})
if(NOT stderr_text MATCHES "bad\\.json" OR NOT stderr_text MATCHES "/routes/0/start_s")
  message(FATAL_ERROR "stderr does not name the file and JSON path:\n${stderr_text}")
endif()
expect_exit2("missing mission" ${WORK}/nope.json --screenshot ${out})
expect_exit2("bad size" ${bad} --screenshot ${out} --size 800by600)
expect_exit2("bad time" ${bad} --screenshot ${out} --at-time soon)
message(STATUS "ok")
