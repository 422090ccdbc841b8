# sweep_models_common: what the models' legacy readers share (FORTRAN card images, FORTRAN number
# edit descriptors, number texts for messages). Model-side: it sees only the model API.
add_library(sweep_models_common STATIC
  src/fortran_cards.cpp
  src/number_text.cpp)
target_include_directories(sweep_models_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sweep_models_common PUBLIC sweep_model_api PRIVATE sweep_warnings)
target_compile_features(sweep_models_common PUBLIC cxx_std_20)
