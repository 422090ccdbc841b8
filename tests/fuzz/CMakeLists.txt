# Fuzzing: libFuzzer targets for every reader of untrusted input, and the regression
# test that replays the inputs they once crashed on.
#
# The regression test is part of every build (label unit). The fuzz targets need clang and are
# built only with -DSWEEP_FUZZ=ON; scripts/fuzz configures build-fuzz that way (together with
# SWEEP_SANITIZE=fuzzer-no-link,address,undefined, so all of sweep carries coverage counters).
option(SWEEP_FUZZ "Build the libFuzzer targets (clang only)" OFF)

add_library(sweep_fuzz_entry STATIC entry.cpp)
target_link_libraries(sweep_fuzz_entry PUBLIC sweep_engine sweep_models PRIVATE sweep_warnings)
target_include_directories(sweep_fuzz_entry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sweep_fuzz_entry PRIVATE SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(fuzz_regression_test regression_test.cpp)
target_link_libraries(fuzz_regression_test PRIVATE sweep_fuzz_entry GTest::gtest_main sweep_warnings)
target_compile_definitions(fuzz_regression_test PRIVATE SWEEP_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/fuzz"
                                                        SWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fuzz_regression_test PROPERTIES LABELS "unit")

if(SWEEP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SWEEP_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # target name -> entry point; importer targets name their importer
  set(sweep_fuzz_targets study results train-deck dymol-deck obs78b-vehicle obs78b-terrain)
  foreach(target IN LISTS sweep_fuzz_targets)
    string(MAKE_C_IDENTIFIER "fuzz_${target}" exe)
    add_executable(${exe} fuzz_target.cpp)
    target_link_libraries(${exe} PRIVATE sweep_fuzz_entry sweep_warnings)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    if(target STREQUAL "results")
      target_compile_definitions(${exe} PRIVATE SWEEP_FUZZ_KIND_RESULTS=1)
    elseif(NOT target STREQUAL "study")
      target_compile_definitions(${exe} PRIVATE SWEEP_FUZZ_IMPORTER="${target}")
    endif()
    set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  endforeach()
endif()
