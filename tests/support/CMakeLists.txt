# Header-only helpers of the model tests (run_outputs.hpp).
add_library(sweep_test_support INTERFACE)
target_include_directories(sweep_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sweep_test_support INTERFACE sweep_model_api)

add_library(sweep_test_models STATIC oscillator_model.cpp)
target_include_directories(sweep_test_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sweep_test_models PUBLIC sweep_model_api PRIVATE sweep_warnings)

add_executable(sweep-testbin sweep_testbin.cpp)
target_link_libraries(sweep-testbin PRIVATE sweep_cli sweep_models sweep_test_models)
set_target_properties(sweep-testbin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
