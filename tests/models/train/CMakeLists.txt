# Tests of the train model (Yin 1980). Labels: unit (force routines, RKGS, input, deck reader),
# validation (Figure 9 of the report), models (the example study under configs/).
foreach(name forces rkgs input importer simulation)
  sweep_add_test(train_${name}_test LABEL unit SOURCES ${name}_test.cpp LINK sweep_model_train sweep_test_support
                 DEFINITIONS SWEEP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data" SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

sweep_add_test(train_figure9_test LABEL validation SOURCES figure9_test.cpp LINK sweep_model_train sweep_test_support
               DEFINITIONS SWEEP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

# The example studies, loaded and validated by the engine's own study reader.
sweep_add_test(train_study_test LABEL models SOURCES study_test.cpp LINK sweep_model_train sweep_test_support sweep_engine
               DEFINITIONS SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
