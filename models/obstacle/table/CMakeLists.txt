# sweep_obstacle_table: the NRMM obstacle table tools of the obstacle model (nrmm-table, interp,
# the obs78b-terrain importer). The obstacle model links it and appends its commands/importers.
add_library(sweep_obstacle_table STATIC
  src/nrmm_table_format.cpp
  src/nrmm_table_from_results.cpp
  src/table_reader.cpp
  src/interpolation.cpp
  src/terrain_file.cpp
  src/cli.cpp
  src/table_commands.cpp)
target_include_directories(sweep_obstacle_table PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sweep_obstacle_table PUBLIC sweep_model_api PRIVATE sweep_models_common sweep_warnings CLI11::CLI11)
target_compile_features(sweep_obstacle_table PUBLIC cxx_std_20)
