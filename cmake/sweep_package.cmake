# cmake --install: what a model built out of tree needs (CONTRIBUTING.md, "A model of your own, out
# of tree"): the model API headers (PREFIX/include/sweep/), the library sweep_model_api, the CMake
# package (find_package(sweep) with sweep_add_model) and the worked example project.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(SWEEP_INSTALL_MODEL_DIR ${CMAKE_INSTALL_LIBDIR}/sweep/models)  # the plug-in folder (engine/app/model_plugins.hpp)

file(STRINGS ${PROJECT_SOURCE_DIR}/engine/model_api/include/sweep/plugin.hpp api_line
     REGEX "model_api_version = [0-9]+;")
string(REGEX REPLACE ".*= ([0-9]+);.*" "\\1" SWEEP_MODEL_API_VERSION "${api_line}")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/model_api/include/sweep DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS sweep_model_api sweep_warnings EXPORT sweepTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/sweep)
install(EXPORT sweepTargets NAMESPACE sweep:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/package/sweepConfig.cmake.in ${PROJECT_BINARY_DIR}/sweepConfig.cmake
                              INSTALL_DESTINATION ${config_dir} PATH_VARS SWEEP_INSTALL_MODEL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sweepConfigVersion.cmake COMPATIBILITY ExactVersion)
install(FILES ${PROJECT_BINARY_DIR}/sweepConfig.cmake ${PROJECT_BINARY_DIR}/sweepConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/package/sweep_add_model.cmake DESTINATION ${config_dir})
# the folder the installed sweep loads plug-ins from exists, empty, from the start
install(DIRECTORY DESTINATION ${SWEEP_INSTALL_MODEL_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/plugin-example/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sweep/plugin-example)
