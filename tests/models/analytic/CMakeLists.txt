# Tests of the analytic test functions: values at hand-computed points and the closed-form indices
# against the figures published for them.
sweep_add_test(analytic_test LABEL unit SOURCES analytic_test.cpp LINK sweep_model_analytic)
