# Regenerates build_info.cpp at every build (git commit and dirty flag change without a re-configure);
# the file is only rewritten when its content changes, so nothing recompiles needlessly.
execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse HEAD OUTPUT_VARIABLE GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0)
  set(GIT_COMMIT "unknown")
endif()
execute_process(COMMAND git -C ${SOURCE_DIR} status --porcelain --untracked-files=no OUTPUT_VARIABLE GIT_STATUS
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(GIT_STATUS STREQUAL "")
  set(GIT_DIRTY 0)
else()
  set(GIT_DIRTY 1)
endif()
configure_file(${INPUT} ${OUTPUT}.tmp @ONLY)
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUTPUT}.tmp ${OUTPUT})
