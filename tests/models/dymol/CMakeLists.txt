# DYMOL model tests (run the model directly, not through the engine).
set(dymol_test_data "${PROJECT_SOURCE_DIR}/tests/data")

# Profiles, profile files, input errors, the deck importer, failed runs.
sweep_add_test(dymol_unit_tests LABEL unit
  SOURCES profile_test.cpp profile_file_test.cpp input_test.cpp importer_test.cpp failure_test.cpp
  LINK sweep_model_dymol sweep_test_support HDF5::HDF5
  DEFINITIONS SWEEP_TEST_DATA_DIR="${dymol_test_data}")

# The reference cases and the analytic checks (flat, step, eigenvalue).
sweep_add_test(dymol_validation_tests LABEL validation
  SOURCES reference_cases_test.cpp sanity_test.cpp
  LINK sweep_model_dymol sweep_test_support Eigen3::Eigen
  DEFINITIONS SWEEP_TEST_DATA_DIR="${dymol_test_data}")

# Every run of every example study configs/dymol-*.json.
sweep_add_test(dymol_configs_test LABEL models
  SOURCES configs_test.cpp
  LINK sweep_model_dymol sweep_test_support
  DEFINITIONS SWEEP_TEST_DATA_DIR="${dymol_test_data}" SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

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
