add_executable(engine_unit_tests
  json_path_test.cpp axes_test.cpp study_test.cpp validate_test.cpp hash_test.cpp input_test.cpp runner_test.cpp
  parameter_builder_test.cpp identity_test.cpp)
target_link_libraries(engine_unit_tests PRIVATE sweep_engine sweep_test_models GTest::gtest_main sweep_warnings)
target_compile_definitions(engine_unit_tests PRIVATE SWEEP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(engine_unit_tests PROPERTIES LABELS "unit")

# The command line's own helpers (sweep submit's quoting, #SBATCH checks, scripts, subprocess).
add_executable(cli_unit_tests submit_scripts_test.cpp)
target_link_libraries(cli_unit_tests PRIVATE sweep_cli GTest::gtest_main sweep_warnings)
gtest_discover_tests(cli_unit_tests PROPERTIES LABELS "unit")
