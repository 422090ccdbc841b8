# sweep_model_api: the narrow interface every model sees (headers + the JSON input reader). Its
# headers live apart from the engine's (model_api/include): a model links only this library, so
# including an engine header from a model does not compile.
# Position-independent: a model plug-in (a shared library built out of tree against the installed
# model API, sweep/plugin.hpp) links it.
include(GNUInstallDirs)
add_library(sweep_model_api STATIC model_api/src/input.cpp model_api/src/input_declarations.cpp)
set_target_properties(sweep_model_api PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(sweep_model_api PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/model_api/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sweep_model_api PUBLIC nlohmann_json::nlohmann_json PRIVATE sweep_warnings)
target_compile_features(sweep_model_api PUBLIC cxx_std_20)

# Build provenance, regenerated at every build.
get_filename_component(SWEEP_COMPILER_NAME ${CMAKE_CXX_COMPILER} NAME)
set(SWEEP_VERSION ${PROJECT_VERSION})
set(SWEEP_COMPILER "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} (${SWEEP_COMPILER_NAME})")
set(SWEEP_BUILD_TYPE ${CMAKE_BUILD_TYPE})
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set(SWEEP_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}")
set(SWEEP_EIGEN_VERSION ${Eigen3_VERSION})
set(SWEEP_TBB_VERSION ${TBB_VERSION})
set(SWEEP_HDF5_VERSION ${HDF5_VERSION})
set(SWEEP_NLOHMANN_VERSION ${nlohmann_json_VERSION})
set(SWEEP_CLI11_VERSION ${CLI11_VERSION})
set(GIT_COMMIT "@GIT_COMMIT@")  # filled in at build time by cmake/build_info.cmake
set(GIT_DIRTY "@GIT_DIRTY@")
configure_file(src/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp.in2 @ONLY)
add_custom_target(sweep_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DINPUT=${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp.in2
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp
  COMMENT "build provenance (git commit, dirty flag)")

# sweep_engine: studies, plans, validation, the runner and the results files. Knows no model.
add_library(sweep_engine STATIC
  src/json_path.cpp src/axes.cpp src/study_json.cpp src/axis_json.cpp src/distribution.cpp src/id_ranges.cpp src/file_params.cpp src/json_limits.cpp src/hash.cpp src/validate.cpp
  src/h5.cpp src/h5_attributes.cpp src/h5_vet.cpp src/chunk_compressor.cpp src/columns.cpp src/layout.cpp src/part_writer.cpp src/assemble.cpp src/assemble_scan.cpp src/spool.cpp src/size_estimate.cpp src/journal.cpp src/h5_reader.cpp
  src/csv_export.cpp src/column_order.cpp src/row_filter.cpp src/decimal_grid.cpp
  src/study_io.cpp src/sampling.cpp src/design.cpp src/design_json.cpp src/sobol_indices.cpp src/morris_effects.cpp
  src/runs_reader.cpp src/analysis.cpp src/analysis_writer.cpp src/summary.cpp src/runner.cpp src/provenance.cpp
  src/identity.cpp src/file_anchor.cpp src/output_lock.cpp src/output_path.cpp src/study_run.cpp
  src/run_inputs.cpp src/stored_runs.cpp src/reuse.cpp src/overrides.cpp src/compare.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_dependencies(sweep_engine sweep_build_info)
target_include_directories(sweep_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sweep_engine PUBLIC sweep_model_api TBB::tbb Threads::Threads
                      PRIVATE ${HDF5_HL_LIBRARIES} HDF5::HDF5 ZLIB::ZLIB sweep_warnings)  # hl first: static archives resolve left to right
target_compile_features(sweep_engine PUBLIC cxx_std_20)
