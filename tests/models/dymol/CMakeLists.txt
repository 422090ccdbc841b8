# DYMOL model tests (run the model directly, not through the engine).
set(dymol_test_data "${PROJECT_SOURCE_DIR}/tests/data")

add_executable(dymol_unit_tests
  profile_test.cpp
  profile_file_test.cpp
  input_test.cpp
  card_deck_test.cpp)
target_link_libraries(dymol_unit_tests PRIVATE sweep_model_dymol GTest::gtest_main sweep_warnings HDF5::HDF5)
target_compile_definitions(dymol_unit_tests PRIVATE SWEEP_TEST_DATA_DIR="${dymol_test_data}")
gtest_discover_tests(dymol_unit_tests PROPERTIES LABELS "unit;models")

add_executable(dymol_validation_tests
  reference_cases_test.cpp
  failure_test.cpp
  configs_test.cpp
  sanity_test.cpp)
target_link_libraries(dymol_validation_tests PRIVATE sweep_model_dymol GTest::gtest_main sweep_warnings Eigen3::Eigen)
target_compile_definitions(dymol_validation_tests PRIVATE SWEEP_TEST_DATA_DIR="${dymol_test_data}" SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dymol_validation_tests PROPERTIES LABELS "validation;models")
