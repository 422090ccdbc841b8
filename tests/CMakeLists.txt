find_package(GTest REQUIRED)
include(GoogleTest)
find_package(benchmark QUIET)

# Python is Debian's interpreter: it has h5py, pandas and matplotlib.
set(SWEEP_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with h5py and pandas")

# Every folder is part of the build: a missing one is an error, never a silently smaller suite.
foreach(dir support unit cli e2e fuzz golden)
  add_subdirectory(${dir})
endforeach()
add_subdirectory(models/common)
foreach(model IN LISTS SWEEP_PRESENT_MODELS)  # each model built has its tests
  add_subdirectory(models/${model})
endforeach()
if(NOT "command" IN_LIST SWEEP_PRESENT_MODELS)  # always built (models/CMakeLists.txt), so always tested
  add_subdirectory(models/command)
endif()
if(benchmark_FOUND)  # Google Benchmark is optional: benchmarks are built, not run by ctest
  add_subdirectory(bench)
endif()
