# Golden answer files (README.md): every output of the models' reference runs, diffed bit for bit.
# Label golden: `ctest -L golden`.
if(NOT TARGET sweep_engine OR NOT TARGET sweep_models)
  return()
endif()

add_library(golden_support STATIC answer_file.cpp compare.cpp)
target_include_directories(golden_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(golden_support PUBLIC sweep_engine sweep_model_api PRIVATE sweep_warnings)

# The comparator on its own: a one-ulp change of any value, a missing or extra case or output.
add_executable(golden_compare_test compare_test.cpp)
target_link_libraries(golden_compare_test PRIVATE golden_support GTest::gtest_main sweep_warnings)
gtest_discover_tests(golden_compare_test PROPERTIES LABELS "golden")
