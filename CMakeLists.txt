cmake_minimum_required(VERSION 3.20)
project(sweep VERSION 0.1.0 LANGUAGES C CXX)

option(SWEEP_BUILD_TESTS "Build the tests and benchmarks" ON)
option(SWEEP_WERROR "Treat warnings as errors" OFF)
set(SWEEP_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
# HDF5 linked statically: the shared libhdf5 brings 34 more shared libraries (curl, gnutls, krb5,
# ldap, ... for its remote drivers) whose loading took ~11 ms of every sweep process's start.
option(SWEEP_HDF5_STATIC "Link HDF5 statically (faster process start)" ON)
set(HDF5_USE_STATIC_LIBRARIES ${SWEEP_HDF5_STATIC})
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(ZLIB REQUIRED)  # the results files' chunks are deflated by the engine itself (chunk_compressor)
if(SWEEP_HDF5_STATIC)
  add_link_options(LINKER:--as-needed)  # what FindHDF5 lists for the drivers we never call stays out
endif()
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_library(sweep_warnings INTERFACE)
# -Wno-missing-field-initializers: GCC 12 warns on C++20 designated initializers that leave members
# to their default member initializers ({.min = 0.0} for a Range), which is their point.
target_compile_options(sweep_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                                                -Wno-missing-field-initializers)
if(SWEEP_WERROR)
  target_compile_options(sweep_warnings INTERFACE -Werror)
endif()

if(SWEEP_SANITIZE)
  add_compile_options(-fsanitize=${SWEEP_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${SWEEP_SANITIZE})
endif()

include(cmake/sweep_helpers.cmake)

add_subdirectory(engine)

# Each model is a library under models/<name>/ (sweep_add_model) that only sees the model interface
# (sweep_model_api). A model listed but missing is an error, not a smaller build.
set(SWEEP_MODELS "train;dymol;obstacle;analytic" CACHE STRING "Models to build (a subset speeds up work on one model)")
add_subdirectory(models/common)  # what the models' legacy readers share
foreach(model IN LISTS SWEEP_MODELS)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/models/${model}/CMakeLists.txt)
    message(FATAL_ERROR "SWEEP_MODELS names \"${model}\" but models/${model}/CMakeLists.txt does not exist")
  endif()
  add_subdirectory(models/${model})
endforeach()
set(SWEEP_PRESENT_MODELS ${SWEEP_MODELS})
add_subdirectory(models)
include(cmake/sweep_package.cmake)  # find_package(sweep) for models built out of tree
add_subdirectory(engine/app)

if(SWEEP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
