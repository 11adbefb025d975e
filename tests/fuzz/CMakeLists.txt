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
