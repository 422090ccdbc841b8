# Golden answer files (README.md): every output of the models' reference runs, diffed bit for bit.
# Label golden: `ctest -L golden`. Regenerate with scripts/golden --update.
if(NOT TARGET sweep_engine OR NOT TARGET sweep_models)
  return()
endif()

add_library(golden_support STATIC answer_file.cpp compare.cpp cases.cpp)
target_include_directories(golden_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(golden_support PUBLIC sweep_engine sweep_model_api PRIVATE sweep_warnings)

# The answer files against the current outputs (and --update to rewrite them).
add_executable(golden_test golden_test.cpp)
target_link_libraries(golden_test PRIVATE golden_support sweep_models GTest::gtest sweep_warnings)
target_compile_definitions(golden_test PRIVATE SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               SWEEP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(golden_test PROPERTIES LABELS "golden")

# The comparator on its own: a one-ulp change of any value, a missing or extra case or output.
add_executable(golden_compare_test compare_test.cpp)
target_link_libraries(golden_compare_test PRIVATE golden_support GTest::gtest_main sweep_warnings)
target_compile_definitions(golden_compare_test PRIVATE SWEEP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(golden_compare_test PROPERTIES LABELS "golden")

# The obstacle model's restated hybrj against Eigen's HybridNonLinearSolver on real OBS78B systems.
if(TARGET sweep_model_obstacle)
  add_executable(golden_hybrid_test hybrid_vs_eigen_test.cpp obstacle_systems.cpp)
  target_link_libraries(golden_hybrid_test PRIVATE sweep_model_obstacle Eigen3::Eigen GTest::gtest_main sweep_warnings)
  target_compile_definitions(golden_hybrid_test PRIVATE SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(golden_hybrid_test PROPERTIES LABELS "golden")
endif()
