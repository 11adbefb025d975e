# The cluster drivers (scripts/cluster): GNU parallel and a Slurm job array (through the stand-in
# sbatch of fake_slurm/) split a Monte Carlo study in 2 shards whose merge equals the whole
# study byte for byte; GNU parallel splits render's frames under the whole run's names.
set(VIZIR_CLUSTER_DEMO ${PROJECT_SOURCE_DIR}/resources/missions/demo.json)
set(VIZIR_CLUSTER_MODES mc-parallel mc-slurm)
if(VIZIR_GUI)
  list(APPEND VIZIR_CLUSTER_MODES frames-parallel)
endif()
foreach(mode IN LISTS VIZIR_CLUSTER_MODES)
  add_test(NAME cluster.${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_check.sh $<TARGET_FILE:vizir-cli>
                   ${VIZIR_CLUSTER_DEMO} ${CMAKE_CURRENT_BINARY_DIR}/${mode} ${mode})
  set_tests_properties(cluster.${mode} PROPERTIES LABELS cli)
endforeach()
if(VIZIR_GUI)
  add_test(NAME cluster.render_bad_shard
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:vizir-cli> -DTEST_NAME=cluster.render_bad_shard
                   "-DARGS=render;${VIZIR_CLUSTER_DEMO};--shard;1/1;--out;${CMAKE_CURRENT_BINARY_DIR}/never_frames"
                   -DEXPECT_RC=2 "-DEXPECT_STDERR=option --shard: '1/1' is not i/n"
                   -P ${PROJECT_SOURCE_DIR}/tests/app/expect_exit.cmake)
  set_tests_properties(cluster.render_bad_shard PROPERTIES LABELS cli)
endif()
vizir_use_test_fonts()
