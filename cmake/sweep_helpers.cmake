# sweep_add_model and sweep_add_test: the one way a model library or a GoogleTest executable is
# declared, so every model gets the same include layout, standard and warnings, and every test a
# label (unit, validation, models, golden: see CONTRIBUTING.md for what each costs).

# sweep_add_model(NAME SOURCES src... [LINK_PUBLIC targets...] [LINK_PRIVATE targets...])
# Defines sweep_model_<NAME> from models/<NAME>/: its public headers are include/models/<NAME>/,
# and it sees the engine only through the model API (sweep_model_api).
function(sweep_add_model name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LINK_PUBLIC;LINK_PRIVATE")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "sweep_add_model(${name}): no SOURCES")
  endif()
  set(target sweep_model_${name})
  add_library(${target} STATIC ${arg_SOURCES})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${target} PUBLIC sweep_model_api ${arg_LINK_PUBLIC} PRIVATE sweep_warnings ${arg_LINK_PRIVATE})
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()

# sweep_add_test(NAME LABEL label SOURCES src... [LINK targets...] [DEFINITIONS defs...] [NO_MAIN])
# A GoogleTest executable whose tests ctest discovers under LABEL. NO_MAIN: the test has its own
# main() (links GTest::gtest instead of GTest::gtest_main).
function(sweep_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_MAIN" "LABEL" "SOURCES;LINK;DEFINITIONS")
  if(NOT arg_LABEL OR NOT arg_SOURCES)
    message(FATAL_ERROR "sweep_add_test(${name}): LABEL and SOURCES are required")
  endif()
  if(arg_NO_MAIN)
    set(gtest GTest::gtest)
  else()
    set(gtest GTest::gtest_main)
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINK} ${gtest} sweep_warnings)
  if(arg_DEFINITIONS)
    target_compile_definitions(${name} PRIVATE ${arg_DEFINITIONS})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${arg_LABEL}")
endfunction()
