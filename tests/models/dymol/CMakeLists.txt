# DYMOL model tests (run the model directly, not through the engine).
set(dymol_test_data "${PROJECT_SOURCE_DIR}/tests/data")

# Profiles, profile files, input errors, the deck importer, failed runs.
add_executable(dymol_unit_tests
  profile_test.cpp
  profile_file_test.cpp
  input_test.cpp
  card_deck_test.cpp
  failure_test.cpp)
target_link_libraries(dymol_unit_tests PRIVATE sweep_model_dymol GTest::gtest_main sweep_warnings HDF5::HDF5)
target_compile_definitions(dymol_unit_tests PRIVATE SWEEP_TEST_DATA_DIR="${dymol_test_data}")
gtest_discover_tests(dymol_unit_tests PROPERTIES LABELS "unit")

# The reference cases and the analytic checks (flat, step, eigenvalue).
add_executable(dymol_validation_tests
  reference_cases_test.cpp
  sanity_test.cpp)
target_link_libraries(dymol_validation_tests PRIVATE sweep_model_dymol GTest::gtest_main sweep_warnings Eigen3::Eigen)
target_compile_definitions(dymol_validation_tests PRIVATE SWEEP_TEST_DATA_DIR="${dymol_test_data}")
gtest_discover_tests(dymol_validation_tests PROPERTIES LABELS "validation")

# Every run of every example study configs/dymol-*.json.
add_executable(dymol_configs_test configs_test.cpp)
target_link_libraries(dymol_configs_test PRIVATE sweep_model_dymol GTest::gtest_main sweep_warnings)
target_compile_definitions(dymol_configs_test PRIVATE SWEEP_TEST_DATA_DIR="${dymol_test_data}" SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dymol_configs_test PROPERTIES LABELS "models")

# Every public header compiles on its own (HighFive's rule): one translation unit per header.
file(GLOB dymol_public_headers RELATIVE "${PROJECT_SOURCE_DIR}/models/dymol/include"
     "${PROJECT_SOURCE_DIR}/models/dymol/include/models/dymol/*.hpp")
set(dymol_header_sources "")
foreach(header IN LISTS dymol_public_headers)
  string(MAKE_C_IDENTIFIER "${header}" stem)
  set(source "${CMAKE_CURRENT_BINARY_DIR}/header_check/${stem}.cpp")
  file(CONFIGURE OUTPUT "${source}" CONTENT "#include \"${header}\"\n")
  list(APPEND dymol_header_sources "${source}")
endforeach()
add_library(dymol_header_check OBJECT ${dymol_header_sources})
target_link_libraries(dymol_header_check PRIVATE sweep_model_dymol sweep_warnings)
add_dependencies(dymol_unit_tests dymol_header_check)
