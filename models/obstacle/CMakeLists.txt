# The obstacle model: NRMM OBS78B obstacle crossing (see README.md).
add_library(sweep_model_obstacle STATIC
  src/preprocess.cpp
  src/obgeom.cpp
  src/wheel.cpp
  src/clear.cpp
  src/forces.cpp
  src/moveb.cpp
  src/trailer.cpp
  src/initial_position.cpp
  src/crossing.cpp
  src/input.cpp
  src/importer.cpp
  src/declarations.cpp
  src/model.cpp)
target_include_directories(sweep_model_obstacle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sweep_model_obstacle PUBLIC sweep_model_api Eigen3::Eigen PRIVATE sweep_models_common sweep_warnings)
target_compile_features(sweep_model_obstacle PUBLIC cxx_std_20)
# The numerical sources: no errno from the math functions (sqrt becomes one instruction, no call
# for the errno of a negative argument; cos/sin/atan are pure to the optimizer), and copy loops
# stay loops (-fno-tree-loop-distribute-patterns: the solver's copies of 3-6 doubles were memcpy
# calls; a GCC flag: clang, the fuzz build's compiler, has no such pass to turn off). Neither changes
# a value (-ffast-math, FMA contraction or reassociation would: not used).
set_source_files_properties(src/obgeom.cpp src/wheel.cpp src/clear.cpp src/forces.cpp src/moveb.cpp src/trailer.cpp
                            src/initial_position.cpp src/crossing.cpp
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno;$<$<CXX_COMPILER_ID:GNU>:-fno-tree-loop-distribute-patterns>")

# The NRMM table text writer, `sweep interp` and the obs78b-terrain importer (library
# sweep_obstacle_table, table/README.md); the model appends them to its commands() and importers().
add_subdirectory(table)
target_link_libraries(sweep_model_obstacle PUBLIC sweep_obstacle_table)
target_compile_definitions(sweep_model_obstacle PRIVATE SWEEP_HAVE_OBSTACLE_TABLE=1)
