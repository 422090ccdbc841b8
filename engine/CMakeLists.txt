# sweep_model_api: the narrow interface every model sees (headers + the JSON input reader).
add_library(sweep_model_api STATIC src/input.cpp)
target_include_directories(sweep_model_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sweep_model_api PUBLIC nlohmann_json::nlohmann_json PRIVATE sweep_warnings)
target_compile_features(sweep_model_api PUBLIC cxx_std_20)
