# The command model's reading of `base.command` (the runs themselves are tested through the CLI,
# tests/cli/test_command_model.py).
sweep_add_test(command_spec_test LABEL unit SOURCES spec_test.cpp LINK sweep_model_command)
target_include_directories(command_spec_test PRIVATE ${PROJECT_SOURCE_DIR}/models/command/src)
