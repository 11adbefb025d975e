# Orbits from a TLE and from an ephemeris file: the sample TLE mission through the
# commands, a broken TLE line refused with its pointer and column, a missing ephemeris file named,
# and a mission flown on the OEM it wrote of itself (scripts/ephemeris_roundtrip.py).
set(VIZIR_TLE_MISSION ${PROJECT_SOURCE_DIR}/resources/missions/sentinel2a_tle.json)
set(VIZIR_ORBIT_OUT ${CMAKE_CURRENT_BINARY_DIR}/orbit_sources)
file(MAKE_DIRECTORY ${VIZIR_ORBIT_OUT})

vizir_cli_expect(cli_tle_check 0 "" check ${VIZIR_TLE_MISSION})
vizir_cli_expect(cli_tle_guidance 0 "" guidance ${VIZIR_TLE_MISSION} --out ${VIZIR_ORBIT_OUT}/tle_guidance.csv)
vizir_cli_expect(cli_tle_represent 0 "" represent ${VIZIR_TLE_MISSION} --interval-s 20
                 --out ${VIZIR_ORBIT_OUT}/tle_fit.json)
vizir_cli_expect(cli_tle_simulate 0 "" simulate ${VIZIR_TLE_MISSION} --out ${VIZIR_ORBIT_OUT}/tle_sim.csv
                 --summary ${VIZIR_ORBIT_OUT}/tle_summary.json)
if(TARGET vizir_render)
  vizir_cli_expect(cli_tle_map_frame 0 "" map-frame ${VIZIR_TLE_MISSION} --at-time 250 --size 320x200
                   --out ${VIZIR_ORBIT_OUT}/tle_map.png)
  vizir_cli_expect(cli_tle_render 0 "" render ${VIZIR_TLE_MISSION} --from 250 --to 251 --fps 1 --size 160x90
                   --out ${VIZIR_ORBIT_OUT}/tle_frames)
endif()
vizir_cli_expect(cli_tle_imv_map 0 "" imv-map ${VIZIR_TLE_MISSION} --grid-deg 10 --step-deg 5
                 --out ${VIZIR_ORBIT_OUT}/tle_imv.csv)

# One checksum digit changed: check names the pointer and column 69, guidance writes nothing.
add_test(NAME cli_tle_bad_checksum_setup
         COMMAND ${CMAKE_COMMAND} -DIN=${VIZIR_TLE_MISSION} -DOUT=${VIZIR_ORBIT_OUT}/bad_checksum.json
                 "-DFROM=9999\"," "-DTO=9990\"," -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/replace_text.cmake)
set_tests_properties(cli_tle_bad_checksum_setup PROPERTIES LABELS cli FIXTURES_SETUP tle_bad)
vizir_cli_expect(cli_tle_bad_checksum 2 "bad_checksum\\.json: /orbit/tle_line1: column 69: checksum 0 does not match"
                 check ${VIZIR_ORBIT_OUT}/bad_checksum.json)
vizir_cli_expect(cli_tle_bad_checksum_guidance 2 "/orbit/tle_line1: column 69"
                 guidance ${VIZIR_ORBIT_OUT}/bad_checksum.json --out ${VIZIR_ORBIT_OUT}/never.csv)
set_tests_properties(cli_tle_bad_checksum cli_tle_bad_checksum_guidance PROPERTIES FIXTURES_REQUIRED tle_bad)

# An ephemeris orbit whose file is missing: named, relative to the scenario's folder.
vizir_cli_expect(cli_ephemeris_missing 2 "missing_ephemeris\\.json: /orbit/file: the ephemeris file .*data/orbit/no_such\\.oem: cannot read the file"
                 check ${VIZIR_TEST_DATA}/orbit/missing_ephemeris.json)
vizir_cli_expect(cli_ephemeris_missing_guidance 2 "/orbit/file: the ephemeris file"
                 guidance ${VIZIR_TEST_DATA}/orbit/missing_ephemeris.json --out ${VIZIR_ORBIT_OUT}/never.csv)

add_test(NAME cli_ephemeris_roundtrip
         COMMAND ${VIZIR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/ephemeris_roundtrip.py
                 ${VIZIR_CLI} ${PROJECT_SOURCE_DIR}/resources/missions/demo.json ${VIZIR_ORBIT_OUT}/roundtrip)
set_tests_properties(cli_ephemeris_roundtrip PROPERTIES LABELS cli)
