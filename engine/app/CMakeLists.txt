# sweep_cli: the command line, shared by the `sweep` binary and the test binary (which adds test models).
add_library(sweep_cli STATIC cli_main.cpp cmd_run.cpp cmd_plan.cpp cmd_models.cpp cmd_info.cpp cmd_import.cpp cmd_merge.cpp cmd_submit.cpp batch_scripts.cpp shell_quote.cpp slurm_options.cpp subprocess.cpp
  cmd_plot.cpp progress.cpp cmd_analyze.cpp cmd_summarize.cpp)
# sweep plot finds scripts/plot.py here (a build runs from its source tree)
target_compile_definitions(sweep_cli PRIVATE SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(sweep_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sweep_cli PUBLIC sweep_engine CLI11::CLI11 PRIVATE HDF5::HDF5 sweep_warnings)

add_executable(sweep main.cpp)
target_link_libraries(sweep PRIVATE sweep_cli sweep_models sweep_warnings)
set_target_properties(sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
