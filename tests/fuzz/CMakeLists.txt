# Fuzzing of the scenario parser. The target source (scenario_fuzz.cpp) is shared by:
#  - scenario_fuzz_replay: ordinary build, a deterministic driver run by ctest as
#    scenario_fuzz_smoke (every file of tests/data plus 20000 seeded mutations);
#  - scenario_fuzzer: libFuzzer, only with -DVIZIR_FUZZ=ON and clang (scripts/fuzz.sh).
add_executable(scenario_fuzz_replay scenario_fuzz.cpp replay_main.cpp)
target_link_libraries(scenario_fuzz_replay PRIVATE vizir_core)
add_test(NAME scenario_fuzz_smoke
         COMMAND scenario_fuzz_replay --mutations 20000 ${PROJECT_SOURCE_DIR}/tests/data)
set_tests_properties(scenario_fuzz_smoke PROPERTIES LABELS fuzz TIMEOUT 300)

if(VIZIR_FUZZ)
  add_executable(scenario_fuzzer scenario_fuzz.cpp)
  target_link_libraries(scenario_fuzzer PRIVATE vizir_core)
  target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
endif()

# The same for the telemetry readers (CCSDS KVN and XML, telemetry CSV): telemetry_fuzz.cpp,
# seeded from the project's own telemetry writers' kind of files (tests/data/telemetry) and, when
# present, the real CCSDS files beside the project (../shared/data/ccsds).
add_executable(telemetry_fuzz_replay telemetry_fuzz.cpp replay_main.cpp)
target_link_libraries(telemetry_fuzz_replay PRIVATE vizir_core)
set(VIZIR_FUZZ_TELEMETRY_SEEDS ${PROJECT_SOURCE_DIR}/tests/data/telemetry)
if(EXISTS ${PROJECT_SOURCE_DIR}/../shared/data/ccsds)
  list(APPEND VIZIR_FUZZ_TELEMETRY_SEEDS ${PROJECT_SOURCE_DIR}/../shared/data/ccsds)
endif()
add_test(NAME telemetry_fuzz_smoke COMMAND telemetry_fuzz_replay --mutations 20000 ${VIZIR_FUZZ_TELEMETRY_SEEDS})
set_tests_properties(telemetry_fuzz_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
if(VIZIR_FUZZ)
  add_executable(telemetry_fuzzer telemetry_fuzz.cpp)
  target_link_libraries(telemetry_fuzzer PRIVATE vizir_core)
  target_link_options(telemetry_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
# Mutation fuzz of the commands (check, guidance, simulate) through vizir-cli's runCli, one forked
# child per run: a fresh seed each run, printed (VIZIR_FUZZ_SEED=S reproduces it); no crash, hang
# or exit 1.
add_executable(cli_fuzz cli_fuzz.cpp)
target_link_libraries(cli_fuzz PRIVATE vizir_cli_commands vizir_core)
file(GLOB VIZIR_CLI_FUZZ_CORPUS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/valid/*.json)
add_test(NAME cli_fuzz_commands
         COMMAND cli_fuzz --work ${CMAKE_CURRENT_BINARY_DIR}/cli_fuzz_work --mutants 200 --simulations 8
                 ${VIZIR_CLI_FUZZ_CORPUS})
set_tests_properties(cli_fuzz_commands PROPERTIES LABELS "fuzz;cli" TIMEOUT 900)
vizir_use_test_fonts()  # cli_fuzz_commands is labelled cli
