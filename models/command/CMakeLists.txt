# sweep_model_command: runs a user's simulator executable once per run (argv, input file, outputs
# all declared in the study).
sweep_add_model(command
  SOURCES
    src/spec.cpp
    src/render.cpp
    src/spawn.cpp
    src/workdir.cpp
    src/child.cpp
    src/read_outputs.cpp
    src/declarations.cpp
    src/model.cpp)
