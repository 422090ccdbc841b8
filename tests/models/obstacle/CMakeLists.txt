# Tests of the obstacle model (NRMM OBS78B). Data: tests/data/obstacle, vehicles: configs/vehicles.
get_filename_component(obstacle_test_data ${CMAKE_CURRENT_SOURCE_DIR}/../../data ABSOLUTE)
get_filename_component(obstacle_configs ${CMAKE_CURRENT_SOURCE_DIR}/../../../configs ABSOLUTE)

function(obstacle_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sweep_model_obstacle sweep_test_support GTest::gtest_main sweep_warnings)
  target_compile_definitions(${name} PRIVATE SWEEP_TEST_DATA_DIR="${obstacle_test_data}"
                                             SWEEP_CONFIG_DIR="${obstacle_configs}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${label}")
endfunction()

obstacle_test(obstacle_geometry_test unit geometry_test.cpp)
obstacle_test(obstacle_clear_test unit clear_test.cpp)
obstacle_test(obstacle_forces_test unit forces_test.cpp)
obstacle_test(obstacle_moveb_test unit moveb_test.cpp)
obstacle_test(obstacle_input_test unit input_test.cpp importer_test.cpp)
obstacle_test(obstacle_model_test models model_test.cpp invariants_test.cpp)
obstacle_test(obstacle_validation_test validation validation_test.cpp)

add_subdirectory(table)

obstacle_test(obstacle_solver_outcomes_test models solver_outcomes_test.cpp)

obstacle_test(obstacle_sampling_test models sampling_test.cpp)
