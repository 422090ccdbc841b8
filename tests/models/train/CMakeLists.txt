# Tests of the train model (Yin 1980). Labels: unit (force routines, RKGS, input, deck reader),
# validation (Figure 9 of the report), models (the example study under configs/).
foreach(name forces rkgs input deck simulation)
  add_executable(train_${name}_test ${name}_test.cpp)
  target_link_libraries(train_${name}_test PRIVATE sweep_model_train GTest::gtest_main sweep_warnings)
  target_compile_definitions(train_${name}_test PRIVATE SWEEP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                                         SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(train_${name}_test PROPERTIES LABELS "unit")
endforeach()

add_executable(train_figure9_test figure9_test.cpp)
target_link_libraries(train_figure9_test PRIVATE sweep_model_train GTest::gtest_main sweep_warnings)
target_compile_definitions(train_figure9_test PRIVATE SWEEP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(train_figure9_test PROPERTIES LABELS "validation")

# The example studies, loaded and validated by the engine's own study reader.
if(TARGET sweep_engine)
  add_executable(train_study_test study_test.cpp)
  target_link_libraries(train_study_test PRIVATE sweep_model_train sweep_engine GTest::gtest_main sweep_warnings)
  target_compile_definitions(train_study_test PRIVATE SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(train_study_test PROPERTIES LABELS "models")
endif()
