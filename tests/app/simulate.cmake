# vizir-cli simulate and mc-merge: a run of the demo mission (one route; the whole mission in one
# loop through the slews, sim_plan_check.cmake) writes sim.csv and summary.json;
# bad input exits with status 2 exactly and a clear message; Monte Carlo shards merge into the
# whole study's figures (mc_merge_check.cmake). vizir_cli_expect() comes from check.cmake.
set(VIZIR_DEMO ${PROJECT_SOURCE_DIR}/resources/missions/demo.json)
set(VIZIR_SIM_DATA ${VIZIR_TEST_DATA}/simulate)
set(VIZIR_SIM_WORK ${CMAKE_CURRENT_BINARY_DIR}/simulate_work)
file(MAKE_DIRECTORY ${VIZIR_SIM_WORK})

add_test(NAME cli_simulate_demo
         COMMAND ${VIZIR_CLI} simulate ${VIZIR_DEMO} --route 1 --step 0.5
                 --out ${VIZIR_SIM_WORK}/sim.csv --summary ${VIZIR_SIM_WORK}/summary.json)
set_tests_properties(cli_simulate_demo PROPERTIES LABELS cli)
add_test(NAME cli_simulate_summary_keys
         COMMAND ${CMAKE_COMMAND} -DFILE=${VIZIR_SIM_WORK}/summary.json -P ${CMAKE_CURRENT_LIST_DIR}/summary_keys.cmake)
set_tests_properties(cli_simulate_summary_keys PROPERTIES LABELS cli DEPENDS cli_simulate_demo)
add_test(NAME cli_simulate_whole_mission
         COMMAND ${VIZIR_CLI} simulate ${VIZIR_DEMO} --step 1
                 --out ${VIZIR_SIM_WORK}/sim_all.csv --summary ${VIZIR_SIM_WORK}/summary_all.json)
set_tests_properties(cli_simulate_whole_mission PROPERTIES LABELS cli)
add_test(NAME cli_simulate_whole_mission_through_slews
         COMMAND ${CMAKE_COMMAND} -DCSV=${VIZIR_SIM_WORK}/sim_all.csv -DFILE=${VIZIR_SIM_WORK}/summary_all.json
                 -P ${CMAKE_CURRENT_LIST_DIR}/sim_plan_check.cmake)
set_tests_properties(cli_simulate_whole_mission_through_slews PROPERTIES LABELS cli DEPENDS cli_simulate_whole_mission)
add_test(NAME cli_simulate_whole_mission_summary_keys
         COMMAND ${CMAKE_COMMAND} -DFILE=${VIZIR_SIM_WORK}/summary_all.json -DNO_BOUND_CHECK=1 -P ${CMAKE_CURRENT_LIST_DIR}/summary_keys.cmake)
set_tests_properties(cli_simulate_whole_mission_summary_keys PROPERTIES LABELS cli DEPENDS cli_simulate_whole_mission)
add_test(NAME cli_simulate_help COMMAND ${VIZIR_CLI} simulate --help)
set_tests_properties(cli_simulate_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: vizir-cli simulate SCENARIO" LABELS cli)

vizir_cli_expect(cli_simulate_unstable_gains 2 "unstable with controller.period_s = 0.1 s" simulate
                 ${VIZIR_SIM_DATA}/unstable_gains.json --out ${VIZIR_SIM_WORK}/never.csv)
vizir_cli_expect(cli_simulate_weak_actuator 2 "weak_actuator.json: /routes/0 .*: at t = [0-9.]+ s the guidance needs .* N m .*can never follow this route"
                 simulate ${VIZIR_SIM_DATA}/weak_actuator.json --route 0 --out ${VIZIR_SIM_WORK}/never.csv)
vizir_cli_expect(cli_simulate_step_above_period 2 "/simulation/step_s: step 0.2 s is longer than the control period"
                 simulate ${VIZIR_SIM_DATA}/step_above_period.json --out ${VIZIR_SIM_WORK}/never.csv)
vizir_cli_expect(cli_simulate_output_step 2 "option --step: output step must be a positive multiple of controller.period_s"
                 simulate ${VIZIR_DEMO} --route 1 --step 0.15 --out ${VIZIR_SIM_WORK}/never.csv)
vizir_cli_expect(cli_simulate_bad_shard 2 "option --shard: '3/2' is not i/n" simulate ${VIZIR_DEMO}
                 --monte-carlo 4 --shard 3/2 --out ${VIZIR_SIM_WORK}/never.csv)
vizir_cli_expect(cli_mc_merge_foreign_file 2 "demo.json: line 1: not a Monte Carlo runs file" mc-merge
                 ${VIZIR_DEMO} --out ${VIZIR_SIM_WORK}/never.csv)
# Each of these checks that its never*.csv was not written (expect_exit.cmake).

add_test(NAME cli_mc_merge_equals_whole_study
         COMMAND ${CMAKE_COMMAND} -DCLI=${VIZIR_CLI} -DSCENARIO=${VIZIR_DEMO} -DWORK=${VIZIR_SIM_WORK}/mc
                 -P ${CMAKE_CURRENT_LIST_DIR}/mc_merge_check.cmake)
set_tests_properties(cli_mc_merge_equals_whole_study PROPERTIES LABELS cli)

# simulate --telemetry (synthesised from the simulated attitude) and --format aem|oem, read back
# by replay.
add_test(NAME cli_simulate_telemetry
         COMMAND ${VIZIR_CLI} simulate ${VIZIR_DEMO} --route 1 --step 0.5 --out ${VIZIR_SIM_WORK}/sim_tm.csv
                 --telemetry ${VIZIR_SIM_WORK}/sim_tm_telemetry.csv --period-s 2 --gaps 730:740 --seed 5)
set_tests_properties(cli_simulate_telemetry PROPERTIES LABELS cli FIXTURES_SETUP sim_tm)
vizir_cli_expect(cli_replay_sim_telemetry 0 "attitude: [0-9]+ samples, period 2 s.*gap of 1[02] s" replay
                 ${VIZIR_SIM_WORK}/sim_tm_telemetry.csv --scenario ${VIZIR_DEMO} --out ${VIZIR_SIM_WORK}/sim_tm_replay.csv)
set_tests_properties(cli_replay_sim_telemetry PROPERTIES FIXTURES_REQUIRED sim_tm)
add_test(NAME cli_simulate_aem COMMAND ${VIZIR_CLI} simulate ${VIZIR_DEMO} --route 1 --step 1 --format aem
         --out ${VIZIR_SIM_WORK}/sim.aem)
set_tests_properties(cli_simulate_aem PROPERTIES LABELS cli FIXTURES_SETUP sim_ccsds)
add_test(NAME cli_simulate_oem COMMAND ${VIZIR_CLI} simulate ${VIZIR_DEMO} --route 1 --step 1 --format oem
         --out ${VIZIR_SIM_WORK}/sim.oem)
set_tests_properties(cli_simulate_oem PROPERTIES LABELS cli FIXTURES_SETUP sim_ccsds)
vizir_cli_expect(cli_replay_sim_ccsds 0 "position: [0-9]+ samples, period 1 s.*attitude: [0-9]+ samples, period 1 s, 1 run"
                 replay ${VIZIR_SIM_WORK}/sim.oem --attitude ${VIZIR_SIM_WORK}/sim.aem --scenario ${VIZIR_DEMO}
                 --out ${VIZIR_SIM_WORK}/sim_ccsds_replay.csv)
set_tests_properties(cli_replay_sim_ccsds PROPERTIES FIXTURES_REQUIRED sim_ccsds)
vizir_cli_expect(cli_simulate_bad_format 2 "--format: expected csv, aem or oem, got 'xml'" simulate ${VIZIR_DEMO}
                 --format xml --out ${VIZIR_SIM_WORK}/never.csv)
vizir_cli_expect(cli_simulate_bad_gaps 2 "--gaps: '9:3' is not FROM_S:TO_S" simulate ${VIZIR_DEMO} --route 1
                 --telemetry ${VIZIR_SIM_WORK}/never_tm.csv --gaps 9:3 --out ${VIZIR_SIM_WORK}/never.csv)
vizir_cli_expect(cli_simulate_mc_telemetry 2 "--telemetry and --format are for a single simulation" simulate
                 ${VIZIR_DEMO} --monte-carlo 2 --telemetry ${VIZIR_SIM_WORK}/never_tm.csv --out ${VIZIR_SIM_WORK}/never.csv)
