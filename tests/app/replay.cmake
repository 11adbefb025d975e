# vizir-cli replay / synth-telemetry / guidance --format: exit codes and messages on the CCSDS
# test files (../shared/data/ccsds, Orekit, Apache-2.0: read where they are, skipped when
# absent), and a synthesise -> replay round trip.
set(VIZIR_CCSDS ${PROJECT_SOURCE_DIR}/../shared/data/ccsds)
function(vizir_cli_expect_ccsds name rc stderr_regex)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI} "-DARGS=${ARGN}" -DEXPECT_RC=${rc}
                   -DTEST_NAME=${name} "-DEXPECT_STDERR=${stderr_regex}" -DREQUIRE=${VIZIR_CCSDS} -P ${VIZIR_EXPECT_EXIT})
  set_tests_properties(${name} PROPERTIES LABELS cli SKIP_REGULAR_EXPRESSION "VIZIR_SKIP:")
endfunction()
set(VIZIR_DEMO ${PROJECT_SOURCE_DIR}/resources/missions/demo.json)
set(VIZIR_TM_OUT ${CMAKE_CURRENT_BINARY_DIR})

vizir_cli_expect_ccsds(cli_replay_iss 0 "position: 25 samples, period 3600 s, 1 run" replay
                 ${VIZIR_CCSDS}/ISS.resampled.truncated.txt --step 60 --out ${VIZIR_TM_OUT}/iss_replay.csv)
vizir_cli_expect_ccsds(cli_replay_aem_earth 0 "attitude: 13 samples, period 0.5 s" replay
                 ${VIZIR_CCSDS}/AEMExample04.txt --out ${VIZIR_TM_OUT}/aem_replay.csv)
# Two files on one epoch (the OEM's, 2017; the AEM is of 2021): the span is years, so a 1 h step.
vizir_cli_expect_ccsds(cli_replay_oem_and_aem 0 "attitude: 13 samples" replay
                 ${VIZIR_CCSDS}/OEMExample5.txt --attitude ${VIZIR_CCSDS}/AEMExample04.txt
                 --step 3600 --out ${VIZIR_TM_OUT}/both_replay.csv)
vizir_cli_expect_ccsds(cli_replay_too_many_rows 2 "option --step: the replay from t = 0.* rows, beyond the limit of 10000000" replay
                 ${VIZIR_CCSDS}/OEMExample5.txt --attitude ${VIZIR_CCSDS}/AEMExample04.txt
                 --out ${VIZIR_TM_OUT}/never.csv)
vizir_cli_expect_ccsds(cli_replay_mars_oem 2 "OEMExample1\\.txt:10: CENTER_NAME = MARS BARYCENTER: the centre is not the Earth"
                 replay ${VIZIR_CCSDS}/OEMExample1.txt --out ${VIZIR_TM_OUT}/never.csv)
vizir_cli_expect_ccsds(cli_replay_mars_aem 2 "AEM-wrong-keyword\\.txt:11: CENTER_NAME" replay
                 ${VIZIR_CCSDS}/AEM-wrong-keyword.txt --out ${VIZIR_TM_OUT}/never.csv)
vizir_cli_expect_ccsds(cli_replay_bad_smooth 2 "--smooth: expected auto or none" replay
                 ${VIZIR_CCSDS}/ISS.resampled.truncated.txt --smooth maybe --out ${VIZIR_TM_OUT}/never.csv)
vizir_cli_expect(cli_replay_missing 2 "no_such\\.csv: cannot read the file" replay
                 ${VIZIR_TEST_DATA}/no_such.csv --out ${VIZIR_TM_OUT}/never.csv)
add_test(NAME cli_replay_help COMMAND ${VIZIR_CLI} replay --help)
set_tests_properties(cli_replay_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: vizir-cli replay TELEMETRY" LABELS cli)

# Synthesise the demo mission's telemetry with a gap and sign flips, then replay it.
add_test(NAME cli_synth_telemetry_demo
         COMMAND ${VIZIR_CLI} synth-telemetry ${VIZIR_DEMO} --gaps 720:730 --sign-flips --seed 3
                 --out ${VIZIR_TM_OUT}/demo_tm.csv)
set_tests_properties(cli_synth_telemetry_demo PROPERTIES LABELS cli FIXTURES_SETUP demo_tm)
vizir_cli_expect(cli_replay_demo_tm 0 "sign flip.*attitude: gap of 11 s .to t = 730 s" replay
                 ${VIZIR_TM_OUT}/demo_tm.csv --scenario ${VIZIR_DEMO} --out ${VIZIR_TM_OUT}/demo_replay.csv)
set_tests_properties(cli_replay_demo_tm PROPERTIES FIXTURES_REQUIRED demo_tm)
vizir_cli_expect(cli_synth_bad_gaps 2 "--gaps: '9:3' is not FROM_S:TO_S" synth-telemetry ${VIZIR_DEMO}
                 --gaps 9:3 --out ${VIZIR_TM_OUT}/never.csv)

# guidance --format aem|oem, read back by replay (the AEM is the camera's: --scenario for the mount).
add_test(NAME cli_guidance_aem COMMAND ${VIZIR_CLI} guidance ${VIZIR_DEMO} --format aem --step 1
         --out ${VIZIR_TM_OUT}/demo.aem)
set_tests_properties(cli_guidance_aem PROPERTIES LABELS cli FIXTURES_SETUP demo_aem)
add_test(NAME cli_guidance_oem COMMAND ${VIZIR_CLI} guidance ${VIZIR_DEMO} --format oem --step 1
         --out ${VIZIR_TM_OUT}/demo.oem)
set_tests_properties(cli_guidance_oem PROPERTIES LABELS cli FIXTURES_SETUP demo_aem)
vizir_cli_expect(cli_replay_guidance_ccsds 0 "attitude: [0-9]+ samples, period 1 s, [0-9] run" replay
                 ${VIZIR_TM_OUT}/demo.oem --attitude ${VIZIR_TM_OUT}/demo.aem --scenario ${VIZIR_DEMO}
                 --out ${VIZIR_TM_OUT}/demo_ccsds_replay.csv)
set_tests_properties(cli_replay_guidance_ccsds PROPERTIES FIXTURES_REQUIRED demo_aem)
vizir_cli_expect(cli_guidance_bad_format 2 "--format: expected csv, aem or oem" guidance ${VIZIR_DEMO}
                 --format xml --out ${VIZIR_TM_OUT}/never.csv)
