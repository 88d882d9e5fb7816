lookout_layer(scenarios PUBLIC lookout_planner lookout_agents PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

# The version and commit written into summary.json and `lookout --version`,
# fixed when the build is configured (re-run cmake to refresh the commit).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE LOOKOUT_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE git_result ERROR_QUIET)
if(NOT git_result EQUAL 0 OR LOOKOUT_GIT_COMMIT STREQUAL "")
  set(LOOKOUT_GIT_COMMIT unknown)
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE git_changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT git_changes STREQUAL "")
    set(LOOKOUT_GIT_COMMIT "${LOOKOUT_GIT_COMMIT}+dirty")
  endif()
endif()
configure_file(version.cpp.in ${PROJECT_BINARY_DIR}/generated/lookout_version.cpp @ONLY)
target_sources(lookout_scenarios PRIVATE ${PROJECT_BINARY_DIR}/generated/lookout_version.cpp)
