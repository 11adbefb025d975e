# vizir-cli check: valid scenarios print "ok" (exit 0); each malformed file in
# tests/data/malformed exits with status 2 exactly and names the file, the JSON path and the
# problem on stderr.
set(VIZIR_EXPECT_EXIT ${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake)

# Runs `vizir-cli ARGS...` and checks the exit status and a stderr regex (see expect_exit.cmake).
function(vizir_cli_expect name rc stderr_regex)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI} "-DARGS=${ARGN}" -DEXPECT_RC=${rc}
                   -DTEST_NAME=${name} "-DEXPECT_STDERR=${stderr_regex}" -P ${VIZIR_EXPECT_EXIT})
  set_tests_properties(${name} PROPERTIES LABELS cli)
endfunction()

add_test(NAME cli_check_demo COMMAND ${VIZIR_CLI} check ${PROJECT_SOURCE_DIR}/resources/missions/demo.json)
set_tests_properties(cli_check_demo PROPERTIES PASS_REGULAR_EXPRESSION "^ok\n$" LABELS cli)
foreach(valid demo everything seed002_fig5 demo_chase_view demo_free_view)
  add_test(NAME cli_check_valid_${valid}
           COMMAND ${CMAKE_COMMAND} -DCMD=${VIZIR_CLI}
                   "-DARGS=check;${VIZIR_TEST_DATA}/valid/${valid}.json" -DEXPECT_RC=0
                   "-DEXPECT_STDOUT=^ok\n$" -P ${VIZIR_EXPECT_EXIT})
  set_tests_properties(cli_check_valid_${valid} PROPERTIES LABELS cli)
endforeach()

# A mission without routes (minimal_sso.json) is a valid draft that loads (the GUI, imv-map and
# map-frame take it), but check judges as guidance does: nothing to guide (README, Exit status).
vizir_cli_expect(cli_check_no_route 2 "minimal_sso\\.json: /routes: the mission has no route to guide" check
                 ${VIZIR_TEST_DATA}/valid/minimal_sso.json)
vizir_cli_expect(cli_guidance_no_route 2 "minimal_sso\\.json: /routes: the mission has no route to guide" guidance
                 ${VIZIR_TEST_DATA}/valid/minimal_sso.json --out ${CMAKE_CURRENT_BINARY_DIR}/never_no_route.csv)
vizir_cli_expect(cli_imv_map_no_route 0 "" imv-map ${VIZIR_TEST_DATA}/valid/minimal_sso.json --grid-deg 2 --step-deg 1
                 --out ${CMAKE_CURRENT_BINARY_DIR}/imv_no_route.csv)

add_test(NAME cli_check_help COMMAND ${VIZIR_CLI} check --help)
set_tests_properties(cli_check_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: vizir-cli check SCENARIO" LABELS cli)
vizir_cli_expect(cli_check_no_argument 2 "usage: vizir-cli check SCENARIO" check)
vizir_cli_expect(cli_check_missing_file 2 "no_such_file\\.json: cannot read the file" check
                 ${VIZIR_TEST_DATA}/no_such_file.json)

# file (tests/data/malformed/NAME.json) and the message it must produce, after "NAME.json: ".
set(VIZIR_MALFORMED
  "syntax_error|line 3, column 13: JSON syntax error"
  "empty|the file is empty"
  "root_not_object|/: expected an object, got an array"
  "overflow|line 59, column 23: number out of range .*1e999"
  "unknown_top_key|/routs: unknown key \\(did you mean routes\\?\\)"
  "unknown_nested_key|/orbit/altitde_km: unknown key \\(did you mean altitude_km\\?\\)"
  "foreign_orbit_key|/orbit/a_km: not a key of a circular orbit"
  "wrong_type|/camera/focal_length_m: expected a number, got a string"
  "latitude_91|/routes/1/points_deg/0: latitude 91 is outside \\[-90, 90\\]"
  "altitude_100|/orbit/altitude_km: altitude 100 is outside \\[150, 40000\\]"
  "focal_zero|/camera/focal_length_m: must be > 0, got 0"
  "negative_start|/routes/0/start_s: must be >= 0, got -5"
  "inertia_asymmetric|/spacecraft/inertia_kg_m2: matrix is not symmetric"
  "inertia_not_pd|/spacecraft/inertia_kg_m2: inertia is not positive definite"
  "bad_law_pair|/routes/0/law: a track route does not take law .route_following."
  "missing_orbit|/orbit: required key .orbit. is missing"
  "bad_epoch|/epoch_utc: .2026-03-32T10:00:00Z. is not a valid UTC time"
  "too_few_points|/routes/1/points_deg: an orthodromic route needs at least 2 points, got 1"
  "step_above_period|/simulation/step_s: step 0.5 s is longer than the control period"
  "overlapping_routes|/routes/1/start_s: /routes/1 .* before /routes/0 .* ends at 615 s: routes overlap"
  "reference_array|/routes/0/reference_array: array index 5 is not in camera.arrays"
  "unknown_ellipsoid|/ellipsoid: unknown ellipsoid .grs80."
  "wrong_format|/format: unsupported format .vizir-scenario/2."
  "unknown_route_kind|/routes/1/kind: unknown route kind .orthodromik."
  "controller_mixture|/controller: give either k_a_N_m and k_w_N_m_s or bandwidth_hz and damping, not a mixture"
  "duplicate_key|/routes/2/law: duplicate key"
  "view_unknown_kind|/view/kind: unknown view kind .chace. \\(did you mean chase\\? expected orbit, chase, sensor or free\\)"
  "view_inside_earth|/view/distance_m: an orbit view's distance from the Earth's centre must exceed the Earth's radius 6378137 m, got 5000000"
  "view_free_up_parallel|/view/free_up_eci: up vector is parallel to the line of sight"
  "view_foreign_key|/view/free_eye_eci_m: not a key of a sensor view"
  "view_fov_170|/view/fov_deg: field of view 170 is outside \\(0, 170\\)"
  "multiple_errors|/camera/focal_length_m: must be > 0.*multiple_errors\\.json: /routes/1/points_deg/0: latitude 91")
foreach(entry IN LISTS VIZIR_MALFORMED)
  string(FIND "${entry}" "|" bar)
  string(SUBSTRING "${entry}" 0 ${bar} file)
  math(EXPR after "${bar} + 1")
  string(SUBSTRING "${entry}" ${after} -1 regex)
  vizir_cli_expect(cli_check_malformed_${file} 2 "${file}\\.json: ${regex}" check
                   ${VIZIR_TEST_DATA}/malformed/${file}.json)
endforeach()

# Every malformed file must have its expected message above.
file(GLOB vizir_malformed_files ${VIZIR_TEST_DATA}/malformed/*.json)
foreach(f IN LISTS vizir_malformed_files)
  get_filename_component(stem ${f} NAME_WE)
  if(NOT TEST cli_check_malformed_${stem})
    message(FATAL_ERROR "tests/data/malformed/${stem}.json has no expected message in check.cmake")
  endif()
endforeach()
