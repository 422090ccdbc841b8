# sweep_model_analytic: the Ishigami and Sobol' G test functions, whose sensitivity indices are known
# in closed form, for checking `sweep analyze` (and any other method) on a real study.
sweep_add_model(analytic
  SOURCES
    src/indices.cpp
    src/ishigami.cpp
    src/sobol_g.cpp)
