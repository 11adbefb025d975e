# The whole Orekit CCSDS corpus (../shared/data/ccsds/orekit-corpus and its earth-centred/,
# SOURCE.md there) through `vizir-cli replay`: every Earth-centred valid file is read (exit 0);
# every file broken on purpose (name says error, inconsistent, wrong, too-, spurious, missing,
# keyword-within) is refused with exit 2 and "FILE:LINE: KEYWORD ..."; a valid file centred
# elsewhere is refused (exit 2) with "the centre is not the Earth". The few valid files that we
# refuse for a reason of ours are listed below with the reason expected. Prints one line per
# file (the table in README.md "CCSDS conformance"); skipped when the corpus is absent.
#   included by tests/app/CMakeLists.txt: defines the test;
#   cmake -DCLI=vizir-cli -DCORPUS=dir -DOUT=dir -P ccsds_corpus.cmake: runs it.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  set(VIZIR_CORPUS ${PROJECT_SOURCE_DIR}/../shared/data/ccsds/orekit-corpus)
  add_test(NAME cli_ccsds_corpus
           COMMAND ${CMAKE_COMMAND} -DCLI=${VIZIR_CLI} -DCORPUS=${VIZIR_CORPUS}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ccsds_corpus -P ${CMAKE_CURRENT_LIST_FILE})
  set_tests_properties(cli_ccsds_corpus PROPERTIES LABELS cli TIMEOUT 600
                       SKIP_REGULAR_EXPRESSION "VIZIR_SKIP:")
  return()
endif()

if(NOT EXISTS "${CORPUS}")
  message(STATUS "VIZIR_SKIP: ${CORPUS} is absent (the corpus lives beside the project, ../shared)")
  return()
endif()

# Valid files we refuse, and why (a regex on stderr).
set(reason_AEMExample08.txt "REF_FRAME_A = STARTRACKER_2: unsupported attitude frame")  # not the body
set(reason_AEMExample13.xml "REF_FRAME_A = LVLH: an orbit-relative frame")  # needs the orbit
set(reason_OEMExample7.txt.pre ":[0-9]+: META_STOP missing")  # a fragment Orekit's test completes
set(reason_OEMExample7.txt.post ":1: no time column")           # its other half (not a message)
set(reason_OEMExample2.txt "TIME_SYSTEM = MRT: times relative to a mission reference epoch")  # Orekit
set(reason_OEMExample9.txt "TIME_SYSTEM = MRT: times relative to a mission reference epoch")  # too needs it given

file(MAKE_DIRECTORY "${OUT}")
file(GLOB top LIST_DIRECTORIES false "${CORPUS}/*")
file(GLOB earth LIST_DIRECTORIES false "${CORPUS}/earth-centred/*")
set(failures "")
set(count 0)
foreach(path ${top} ${earth})
  get_filename_component(name "${path}" NAME)
  if(name STREQUAL "SOURCE.md")
    continue()
  endif()
  math(EXPR count "${count} + 1")
  string(REPLACE "${CORPUS}/" "" shown "${path}")
  file(STRINGS "${path}" centres REGEX "CENTER_NAME")
  set(elsewhere FALSE)
  foreach(c ${centres})
    string(TOUPPER "${c}" cu)
    if(NOT cu MATCHES "CENTER_NAME[ \t]*=[ \t]*EARTH[ \t]*$" AND NOT cu MATCHES "<CENTER_NAME>[ \t]*EARTH[ \t]*<")
      set(elsewhere TRUE)
    endif()
  endforeach()
  string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" name_re "${name}")
  if(name MATCHES "error|inconsistent|wrong|too-|spurious|missing|keyword-within")
    set(kind broken)
    set(rc_want 2)
    set(re_want "${name_re}:[0-9]+: ")
  elseif(DEFINED reason_${name})
    set(kind "ours")
    set(rc_want 2)
    set(re_want "${reason_${name}}")
  elseif(elsewhere)
    set(kind not-earth)
    set(rc_want 2)
    set(re_want "${name_re}:[0-9]+: CENTER_NAME = .*: the centre is not the Earth")
  else()
    set(kind valid)
    set(rc_want 0)
    set(re_want "replay: ")
  endif()
  execute_process(COMMAND ${CLI} replay "${path}" --step 60 --out "${OUT}/replay.csv"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  string(REGEX REPLACE "\n.*" "" first "${err}")
  if(rc STREQUAL "${rc_want}" AND err MATCHES "${re_want}")
    set(verdict ok)
  else()
    set(verdict FAIL)
    string(APPEND failures "  ${shown}: expected exit ${rc_want} and /${re_want}/, got exit ${rc}: ${err}\n")
  endif()
  message(STATUS "| ${shown} | ${kind} | ${rc} | ${first} | ${verdict}")
endforeach()
if(failures)
  message(FATAL_ERROR "CCSDS corpus:\n${failures}")
endif()
message(STATUS "CCSDS corpus: all ${count} files as expected")
