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
