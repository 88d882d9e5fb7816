include(GoogleTest)

# What every test folder shares (tests/fixtures/): a temporary folder, a file's bytes,
# scenario texts more than one folder needs.
add_library(lookout_test_fixtures STATIC fixtures/temp_dir.cpp fixtures/scenario_texts.cpp)
target_include_directories(lookout_test_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# One GoogleTest binary per layer, lookout_LAYER_tests, from tests/LAYER/*_test.cpp.
# Tests run from the source tree, so that scenario and map paths read as in the README.
foreach(layer ${LOOKOUT_LAYERS})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  if(NOT sources)
    continue()
  endif()
  file(GLOB helpers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_fixture.cpp)
  add_executable(lookout_${layer}_tests ${sources} ${helpers})
  target_link_libraries(lookout_${layer}_tests PRIVATE lookout_${layer} lookout_test_fixtures GTest::gtest_main GTest::gmock nlohmann_json::nlohmann_json)
  target_compile_definitions(lookout_${layer}_tests PRIVATE
    LOOKOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LOOKOUT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    LOOKOUT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(lookout_${layer}_tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300)
endforeach()

# The command-line tests run the built `lookout` itself.
if(TARGET lookout_apps_tests)
  add_dependencies(lookout_apps_tests lookout)
endif()

# End to end on Slurm: a sweep as a job array on a throwaway one-node cluster,
# merged, matches the same sweep run in one process. Needs root, slurm-wlm and
# munge (scripts/setup-cluster); skipped otherwise. `ctest -L cluster` runs it.
add_test(NAME cluster.slurm_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_sweep_test.sh $<TARGET_FILE:lookout> ${PROJECT_SOURCE_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster.slurm_sweep PROPERTIES
  SKIP_RETURN_CODE 77
  TIMEOUT 900
  RUN_SERIAL TRUE
  LABELS cluster)
