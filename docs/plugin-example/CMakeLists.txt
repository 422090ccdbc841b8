# A model of your own, built out of sweep's tree against an installed sweep:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/sweep/is/installed
#   cmake --build build
#   SWEEP_MODEL_PATH=$PWD/build/sweep-models sweep run study.json
# or `cmake --install build --prefix /where/sweep/is/installed` and plain `sweep run study.json`.
cmake_minimum_required(VERSION 3.20)
project(oscillator_plugin LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(sweep REQUIRED)

sweep_add_model(oscillator SOURCES oscillator.cpp)
