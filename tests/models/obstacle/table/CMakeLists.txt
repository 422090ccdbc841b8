# Tests of the NRMM obstacle table tools (sweep_obstacle_table): added by
# tests/models/obstacle/CMakeLists.txt.
set(obstacle_table_tests
  test_nrmm_table_format
  test_table_from_results
  test_table_reader
  test_interpolation
  test_terrain_file
  test_table_cli
  test_table_chain
  test_flagged_cells)
foreach(test IN LISTS obstacle_table_tests)
  add_executable(obstacle_table_${test} ${test}.cpp)
  target_link_libraries(obstacle_table_${test} PRIVATE sweep_obstacle_table GTest::gtest_main sweep_warnings)
  target_compile_definitions(obstacle_table_${test} PRIVATE SWEEP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(obstacle_table_${test} PROPERTIES LABELS "unit")
endforeach()

# Every public header compiles on its own (HighFive's rule): one generated source per header.
get_filename_component(obstacle_table_include ${CMAKE_CURRENT_SOURCE_DIR}/../../../../models/obstacle/table/include ABSOLUTE)
file(GLOB_RECURSE obstacle_table_headers RELATIVE ${obstacle_table_include} ${obstacle_table_include}/*.hpp)
set(obstacle_table_header_sources "")
foreach(header IN LISTS obstacle_table_headers)
  string(MAKE_C_IDENTIFIER ${header} stem)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${stem}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n#include \"${header}\"\n")
  list(APPEND obstacle_table_header_sources ${source})
endforeach()
add_library(obstacle_table_header_check OBJECT ${obstacle_table_header_sources})
target_link_libraries(obstacle_table_header_check PRIVATE sweep_obstacle_table sweep_warnings)
