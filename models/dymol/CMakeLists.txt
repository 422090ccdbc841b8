# DYMOL (Ahmad & Lytton, TTI Research Report 164-2): dynamic wheel loads at grade crossings.
add_library(sweep_model_dymol STATIC
  src/generated_profiles.cpp
  src/profile_pipeline.cpp
  src/profile_file.cpp
  src/simulation.cpp
  src/params_json.cpp
  src/declarations.cpp
  src/card_deck.cpp
  src/model.cpp)
target_include_directories(sweep_model_dymol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sweep_model_dymol PUBLIC sweep_model_api PRIVATE sweep_warnings HDF5::HDF5)
target_compile_features(sweep_model_dymol PUBLIC cxx_std_20)
