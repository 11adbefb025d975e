# ctest layers.install_consumer: `cmake --install` into a fresh prefix, then configure, build and
# run tests/consumer (find_package(Vizir), Vizir::core) against it with the build's compiler.
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
file(GLOB_RECURSE installed RELATIVE ${prefix} ${prefix}/*)
foreach(f include/vizir/core/earth/ellipsoid.hpp include/vizir/core/mission/mission.hpp
          cmake/Vizir/VizirConfig.cmake cmake/Vizir/VizirTargets.cmake)
  if(NOT installed MATCHES "(^|;)([^;]*/)?${f}(;|$)")
    message(FATAL_ERROR "the install has no ${f}; it has: ${installed}")
  endif()
endforeach()
set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("configure" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK}/build -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX} ${launcher}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run("build" ${CMAKE_COMMAND} --build ${WORK}/build)
run("run" ${WORK}/build/vizir_consumer)
message(STATUS "${run_output}")
