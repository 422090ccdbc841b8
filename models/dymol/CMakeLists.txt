# DYMOL (Ahmad & Lytton, TTI Research Report 164-2): dynamic wheel loads at grade crossings.
# HDF5: the profile files it reads (src/profile_file.cpp).
sweep_add_model(dymol
  SOURCES
    src/generated_profiles.cpp
    src/profile_pipeline.cpp
    src/profile_file.cpp
    src/simulation.cpp
    src/input.cpp
    src/declarations.cpp
    src/importer.cpp
    src/model.cpp
  LINK_PRIVATE HDF5::HDF5 sweep_models_common)
