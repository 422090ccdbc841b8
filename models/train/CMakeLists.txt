# sweep_model_train: Yin (1980) longitudinal-vertical train action model (FRA/ORD-76/278).
sweep_add_model(train
  SOURCES
    src/car_fields.cpp
    src/input.cpp
    src/forces.cpp
    src/train_system.cpp
    src/fct.cpp
    src/observation.cpp
    src/simulation.cpp
    src/printed_value.cpp
    src/importer.cpp
    src/declarations.cpp
    src/model.cpp
  LINK_PRIVATE sweep_models_common)
