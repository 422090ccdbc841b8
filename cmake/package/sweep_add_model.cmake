# sweep_add_model(NAME SOURCES src... [LINK targets...])
# Builds the model plug-in NAME.so from SOURCES (one of them says SWEEP_MODEL_PLUGIN(factory),
# sweep/plugin.hpp) against the installed model API, into ${CMAKE_BINARY_DIR}/sweep-models/, and
# installs it into PREFIX/${sweep_MODEL_INSTALL_DIR}: `cmake --install BUILD --prefix P` with P the
# prefix sweep is installed in puts it where that `sweep` loads it. Elsewhere, name the folder (or
# the file) in SWEEP_MODEL_PATH.
function(sweep_add_model name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LINK")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "sweep_add_model(${name}): no SOURCES")
  endif()
  add_library(${name} MODULE ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE sweep::sweep_model_api ${arg_LINK})
  target_compile_features(${name} PRIVATE cxx_std_20)
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
                                           LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/sweep-models)
  install(TARGETS ${name} LIBRARY DESTINATION ${sweep_MODEL_INSTALL_DIR})
endfunction()
