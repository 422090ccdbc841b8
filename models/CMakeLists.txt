# sweep_models: the explicit registry of every model (no static self-registration).
# The command model (any simulator executable) ports no report and costs nothing to build: it is
# always present, whatever SWEEP_MODELS selects.
if(NOT "command" IN_LIST SWEEP_PRESENT_MODELS)
  add_subdirectory(command)
  list(APPEND SWEEP_PRESENT_MODELS command)
endif()
add_library(sweep_models STATIC register_all.cpp)
target_include_directories(sweep_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sweep_models PUBLIC sweep_model_api PRIVATE sweep_warnings)
foreach(model IN LISTS SWEEP_PRESENT_MODELS)
  target_link_libraries(sweep_models PUBLIC sweep_model_${model})
  string(TOUPPER ${model} upper)
  target_compile_definitions(sweep_models PRIVATE SWEEP_HAVE_${upper}=1)
endforeach()
