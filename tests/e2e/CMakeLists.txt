# End-to-end tests against real services (a single-node Slurm started by the test itself).
set(e2e_env "SWEEP_TESTBIN=$<TARGET_FILE:sweep-testbin>;SWEEP_BIN=$<TARGET_FILE:sweep>;SWEEP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_test(NAME e2e_slurm COMMAND ${SWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.py -v)
set_tests_properties(e2e_slurm PROPERTIES LABELS "e2e" ENVIRONMENT "${e2e_env}" TIMEOUT 900 RUN_SERIAL TRUE)
add_test(NAME e2e_readme COMMAND ${SWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_readme.py -v)
set_tests_properties(e2e_readme PROPERTIES LABELS "e2e" ENVIRONMENT "${e2e_env}" TIMEOUT 1200 RUN_SERIAL TRUE)
