# sweep_cli: the command line, shared by the `sweep` binary and the test binary (which adds test models).
add_library(sweep_cli STATIC cli_main.cpp cmd_run.cpp cmd_plan.cpp cmd_models.cpp cmd_info.cpp cmd_export.cpp cmd_import.cpp cmd_merge.cpp parts_summary.cpp info_document.cpp cmd_submit.cpp cmd_compare.cpp batch_scripts.cpp shell_quote.cpp slurm_options.cpp subprocess.cpp
  cmd_plot.cpp progress.cpp cmd_analyze.cpp cmd_summarize.cpp
  durations.cpp data_dir.cpp model_plugins.cpp submission.cpp submission_status.cpp cmd_status.cpp)
# sweep plot finds plot.py beside an installed binary (PREFIX/share/sweep/python), else in the
# source tree it was built from
include(GNUInstallDirs)
set(SWEEP_INSTALL_PYTHON_DIR ${CMAKE_INSTALL_DATADIR}/sweep/python)
file(RELATIVE_PATH installed_python_dir /${CMAKE_INSTALL_BINDIR} /${SWEEP_INSTALL_PYTHON_DIR})
# and model plug-ins in PREFIX/lib/sweep/models (SWEEP_INSTALL_MODEL_DIR, cmake/sweep_package.cmake)
file(RELATIVE_PATH installed_plugin_dir /${CMAKE_INSTALL_BINDIR} /${SWEEP_INSTALL_MODEL_DIR})
target_compile_definitions(sweep_cli PRIVATE SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SWEEP_INSTALLED_PYTHON_DIR="${installed_python_dir}"
                                             SWEEP_INSTALLED_PLUGIN_DIR="${installed_plugin_dir}")
target_include_directories(sweep_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sweep_cli PUBLIC sweep_engine CLI11::CLI11 ${CMAKE_DL_LIBS} PRIVATE HDF5::HDF5 sweep_warnings)

add_executable(sweep main.cpp)
target_link_libraries(sweep PRIVATE sweep_cli sweep_models sweep_warnings)
set_target_properties(sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# cmake --install build --prefix P: P/bin/sweep, its Python scripts and module, the example studies
install(TARGETS sweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot.py DESTINATION ${SWEEP_INSTALL_PYTHON_DIR})
# plot.py's helpers (plot_xy.py, plot_sensitivity.py, ...) and the loader it imports
file(GLOB plot_helpers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/plot_*.py)
install(FILES ${plot_helpers} ${PROJECT_SOURCE_DIR}/scripts/sweep_results.py DESTINATION ${SWEEP_INSTALL_PYTHON_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sweep/configs)
