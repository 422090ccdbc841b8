# sweep_model_train: Yin (1980) longitudinal-vertical train action model (FRA/ORD-76/278).
sweep_add_model(train
  SOURCES
    src/car_fields.cpp
    src/input.cpp
    src/forces.cpp
    src/simulation.cpp
    src/deck.cpp
    src/declarations.cpp
    src/model.cpp)
