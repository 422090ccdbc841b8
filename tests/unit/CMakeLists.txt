sweep_add_test(engine_unit_tests LABEL unit
  SOURCES json_path_test.cpp axes_test.cpp study_test.cpp validate_test.cpp hash_test.cpp input_test.cpp output_builder_test.cpp runner_test.cpp
          input_declarations_test.cpp integer_outputs_test.cpp id_ranges_test.cpp
          parameter_builder_test.cpp identity_test.cpp sensitivity_test.cpp design_study_test.cpp distribution_test.cpp
  LINK sweep_engine sweep_test_models
  DEFINITIONS SWEEP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

# The command line's own helpers (sweep submit's quoting, #SBATCH checks, scripts, subprocess, exit codes).
sweep_add_test(cli_unit_tests LABEL unit SOURCES submit_scripts_test.cpp exit_code_test.cpp cli_text_test.cpp LINK sweep_cli)
