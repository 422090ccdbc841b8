# Google Benchmarks: built, not run by ctest. Run them with scripts/bench.
# A model's benchmark is tests/bench/<model>_bench.cpp and links only that model's library.
# Every model built has one (a missing <model>_bench.cpp is a configure error).
foreach(model IN LISTS SWEEP_PRESENT_MODELS)
  add_executable(${model}_bench ${model}_bench.cpp)
  target_link_libraries(${model}_bench PRIVATE sweep_model_${model} benchmark::benchmark_main sweep_warnings)
  target_compile_definitions(${model}_bench PRIVATE SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_executable(engine_bench engine_bench.cpp)
target_link_libraries(engine_bench PRIVATE sweep_engine benchmark::benchmark_main sweep_warnings)
