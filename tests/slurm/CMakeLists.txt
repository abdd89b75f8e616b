# A real single-node Slurm cluster (cluster.sh) for the tests that submit to it. The fixture starts
# it before the first test that needs it and stops it after the last, also when a test fails. Where
# Slurm cannot start, start and every test that needs the cluster skip, saying why.
set(HELIOGRAPH_SLURM_DIR ${CMAKE_CURRENT_BINARY_DIR}/cluster)
add_test(NAME slurm.cluster_start COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster.sh start ${HELIOGRAPH_SLURM_DIR})
add_test(NAME slurm.cluster_stop COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster.sh stop ${HELIOGRAPH_SLURM_DIR})
set_tests_properties(slurm.cluster_start PROPERTIES FIXTURES_SETUP slurm_cluster SKIP_RETURN_CODE 77 LABELS slurm)
set_tests_properties(slurm.cluster_stop PROPERTIES FIXTURES_CLEANUP slurm_cluster LABELS slurm)

# heliograph_slurm_test(NAME COMMAND...): a test on the cluster (skips with the reason when it is down).
function(heliograph_slurm_test name)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED slurm_cluster SKIP_RETURN_CODE 77 LABELS slurm
                       RESOURCE_LOCK slurm_cluster TIMEOUT 900 ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
endfunction()

heliograph_slurm_test(slurm.smoke ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.sh ${HELIOGRAPH_SLURM_DIR})
heliograph_slurm_test(slurm.submit ${CMAKE_CURRENT_SOURCE_DIR}/submit_test.sh ${HELIOGRAPH_SLURM_DIR}
                      $<TARGET_FILE:heliograph> ${CMAKE_SOURCE_DIR})

# Without the cluster: --dry-run's scripts and the usage mistakes.
add_test(NAME slurm.submit_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/submit_cli_test.sh $<TARGET_FILE:heliograph>
                                       ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm.submit_cli PROPERTIES LABELS slurm TIMEOUT 300 ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
