# Tests of the models' shared library (models/common: FORTRAN cards and number texts).
sweep_add_test(models_common_test LABEL unit SOURCES fortran_test.cpp LINK sweep_models_common)
