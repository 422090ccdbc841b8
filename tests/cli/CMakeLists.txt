# CLI tests: real processes (the sweep binaries) and real files (HDF5 opened by Debian's h5py).
set(cli_env "SWEEP_TESTBIN=$<TARGET_FILE:sweep-testbin>;SWEEP_BIN=$<TARGET_FILE:sweep>;SWEEP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
foreach(test engine_cli bad_studies python_api durability plots)
  add_test(NAME cli_${test} COMMAND ${SWEEP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_${test}.py -v)
  set_tests_properties(cli_${test} PROPERTIES LABELS "cli" ENVIRONMENT "${cli_env}" TIMEOUT 300)
endforeach()
