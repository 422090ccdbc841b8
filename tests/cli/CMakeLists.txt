# CLI tests: real processes (the sweep binaries) and real files (HDF5 opened by Debian's h5py).
# Every tests/cli/test_*.py is one ctest test.
set(cli_env "SWEEP_TESTBIN=$<TARGET_FILE:sweep-testbin>;SWEEP_BIN=$<TARGET_FILE:sweep>;SWEEP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(path IN LISTS cli_tests)
  get_filename_component(name ${path} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME cli_${name} COMMAND ${SWEEP_PYTHON} ${path} -v)
  set_tests_properties(cli_${name} PROPERTIES LABELS "cli" ENVIRONMENT "${cli_env}" TIMEOUT 600)
endforeach()
