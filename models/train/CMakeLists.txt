# sweep_model_train: Yin (1980) longitudinal-vertical train action model (FRA/ORD-76/278).
add_library(sweep_model_train STATIC
  src/car_fields.cpp
  src/input.cpp
  src/forces.cpp
  src/simulation.cpp
  src/deck.cpp
  src/declarations.cpp
  src/model.cpp)
target_include_directories(sweep_model_train PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sweep_model_train PUBLIC sweep_model_api PRIVATE sweep_warnings)
target_compile_features(sweep_model_train PUBLIC cxx_std_20)
