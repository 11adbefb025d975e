# AEM body frames (core/telemetry/attitude_frame.hpp) through the CLI, on a mission whose camera
# is mounted 10 deg about camera X (tests/data/valid/mounted_camera.json): our AEMs (INSTRUMENT_1
# = the camera) replayed with --scenario give the same body attitude as body-attitude CSV
# telemetry of the same motion; without --scenario, or with another body frame, exit 2.
set(VIZIR_MOUNTED ${VIZIR_TEST_DATA}/valid/mounted_camera.json)
set(VIZIR_FR ${CMAKE_CURRENT_BINARY_DIR}/frames_work)
file(MAKE_DIRECTORY ${VIZIR_FR})
set(VIZIR_SCRIPTS ${CMAKE_CURRENT_LIST_DIR}/scripts)
set(VIZIR_NO_NOISE --noise-position-m 0 --noise-velocity-m-s 0 --noise-attitude-arcsec 0 --period-s 1)

function(vizir_frames_setup name fixture)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS cli FIXTURES_SETUP ${fixture})
endfunction()

# Guidance: AEM + OEM, and noise-free body telemetry from the same plan (synth-telemetry).
vizir_frames_setup(cli_frames_guidance_aem frames_guidance
                   ${VIZIR_CLI} guidance ${VIZIR_MOUNTED} --format aem --step 1 --out ${VIZIR_FR}/g.aem)
vizir_frames_setup(cli_frames_guidance_oem frames_guidance
                   ${VIZIR_CLI} guidance ${VIZIR_MOUNTED} --format oem --step 1 --out ${VIZIR_FR}/g.oem)
vizir_frames_setup(cli_frames_synth frames_guidance
                   ${VIZIR_CLI} synth-telemetry ${VIZIR_MOUNTED} ${VIZIR_NO_NOISE} --out ${VIZIR_FR}/g_tm.csv)
vizir_frames_setup(cli_frames_replay_aem frames_replays
                   ${VIZIR_CLI} replay ${VIZIR_FR}/g.oem --attitude ${VIZIR_FR}/g.aem --scenario ${VIZIR_MOUNTED}
                   --smooth none --step 1 --out ${VIZIR_FR}/g_aem_replay.csv)
vizir_frames_setup(cli_frames_replay_csv frames_replays
                   ${VIZIR_CLI} replay ${VIZIR_FR}/g_tm.csv --scenario ${VIZIR_MOUNTED}
                   --smooth none --step 1 --out ${VIZIR_FR}/g_csv_replay.csv)
set_tests_properties(cli_frames_replay_aem cli_frames_replay_csv PROPERTIES FIXTURES_REQUIRED frames_guidance)
add_test(NAME cli_frames_guidance_aem_is_body
         COMMAND ${CMAKE_COMMAND} -DA=${VIZIR_FR}/g_aem_replay.csv -DB=${VIZIR_FR}/g_csv_replay.csv
                 -DTOL_NANO=1000 -DMIN_ROWS=200 -P ${VIZIR_SCRIPTS}/replay_quaternions_match.cmake)
set_tests_properties(cli_frames_guidance_aem_is_body PROPERTIES LABELS cli FIXTURES_REQUIRED frames_replays)

# Simulation: one run writes the AEM (camera) and the telemetry CSV (body); replays agree.
vizir_frames_setup(cli_frames_simulate frames_sim
                   ${VIZIR_CLI} simulate ${VIZIR_MOUNTED} --route 0 --step 1 --format aem --out ${VIZIR_FR}/s.aem
                   --telemetry ${VIZIR_FR}/s_tm.csv ${VIZIR_NO_NOISE})
vizir_frames_setup(cli_frames_replay_sim_aem frames_sim_replays
                   ${VIZIR_CLI} replay ${VIZIR_FR}/s.aem --scenario ${VIZIR_MOUNTED} --smooth none --step 1
                   --out ${VIZIR_FR}/s_aem_replay.csv)
vizir_frames_setup(cli_frames_replay_sim_csv frames_sim_replays
                   ${VIZIR_CLI} replay ${VIZIR_FR}/s_tm.csv --scenario ${VIZIR_MOUNTED} --smooth none --step 1
                   --out ${VIZIR_FR}/s_csv_replay.csv)
set_tests_properties(cli_frames_replay_sim_aem cli_frames_replay_sim_csv PROPERTIES FIXTURES_REQUIRED frames_sim)
add_test(NAME cli_frames_simulate_aem_is_body
         COMMAND ${CMAKE_COMMAND} -DA=${VIZIR_FR}/s_aem_replay.csv -DB=${VIZIR_FR}/s_csv_replay.csv
                 -DTOL_NANO=1000 -DMIN_ROWS=70 -P ${VIZIR_SCRIPTS}/replay_quaternions_match.cmake)
set_tests_properties(cli_frames_simulate_aem_is_body PROPERTIES LABELS cli FIXTURES_REQUIRED frames_sim_replays)

# Refusals: the camera without a scenario; a star tracker's attitude (REF_FRAME_B on line 11).
vizir_cli_expect(cli_frames_camera_needs_scenario 2
                 "g\\.aem:11: REF_FRAME_B = INSTRUMENT_1 is the camera: .*camera\\.mount_quat_cam_from_body; give --scenario S"
                 replay ${VIZIR_FR}/g.oem --attitude ${VIZIR_FR}/g.aem --out ${VIZIR_FR}/never.csv)
set_tests_properties(cli_frames_camera_needs_scenario PROPERTIES FIXTURES_REQUIRED frames_guidance)
vizir_frames_setup(cli_frames_edit_star_tracker frames_star_tracker
                   ${CMAKE_COMMAND} -DIN=${VIZIR_FR}/g.aem -DOUT=${VIZIR_FR}/st.aem
                   "-DFROM=REF_FRAME_B = INSTRUMENT_1" "-DTO=REF_FRAME_B = STAR_TRACKER_1"
                   -P ${VIZIR_SCRIPTS}/replace_text.cmake)
set_tests_properties(cli_frames_edit_star_tracker PROPERTIES FIXTURES_REQUIRED frames_guidance)
vizir_cli_expect(cli_frames_star_tracker_refused 2
                 "st\\.aem:11: REF_FRAME_B = STAR_TRACKER_1: unsupported attitude frame .supported: SC_BODY_n"
                 replay ${VIZIR_FR}/st.aem --scenario ${VIZIR_MOUNTED} --out ${VIZIR_FR}/never.csv)
set_tests_properties(cli_frames_star_tracker_refused PROPERTIES FIXTURES_REQUIRED frames_star_tracker)
