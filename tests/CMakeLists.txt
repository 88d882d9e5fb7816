include(GoogleTest)

# What every test folder shares (tests/fixtures/): a temporary folder, a file's bytes,
# scenario texts more than one folder needs, and the floor plans of tests/fixtures/maps/
# (drawn by its draw_maps.py), which tests find through LOOKOUT_TEST_MAPS_DIR.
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
    LOOKOUT_TEST_MAPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures/maps")
  gtest_discover_tests(lookout_${layer}_tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300)
endforeach()

# The command-line tests run the built `lookout` itself.
if(TARGET lookout_apps_tests)
  add_dependencies(lookout_apps_tests lookout)
endif()

# The committed test maps are exactly what tests/fixtures/maps/draw_maps.py draws,
# so the geometry its docstring gives (and the tests' hand-worked values rely on)
# is the geometry in the files. Without a python3 the test reports itself skipped.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME fixtures.maps_match_draw_maps
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/maps/draw_maps.py --check)
else()
  add_test(NAME fixtures.maps_match_draw_maps
    COMMAND sh -c "echo 'no python3: cannot compare tests/fixtures/maps with draw_maps.py'; exit 77")
endif()
set_tests_properties(fixtures.maps_match_draw_maps PROPERTIES SKIP_RETURN_CODE 77)

# The same for the built-in scenarios' floor plans (scenarios/maps/), run from
# the source tree as the scripts expect.
foreach(script make_office_map make_ward_map)
  if(Python3_Interpreter_FOUND)
    add_test(NAME scenarios.${script}_matches
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/${script}.py --check
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  else()
    add_test(NAME scenarios.${script}_matches
      COMMAND sh -c "echo 'no python3: cannot compare scenarios/maps with scripts/${script}.py'; exit 77")
  endif()
  set_tests_properties(scenarios.${script}_matches PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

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

# The bad-input corpus (tests/corpus/: cases/ and manifest.tsv, written by
# make_corpus.py): every case's exit code and message, a timeout each, and
# nothing left behind. A second test checks the committed corpus is what the
# script writes.
if(Python3_Interpreter_FOUND)
  add_test(NAME corpus.bad_input
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_corpus.py $<TARGET_FILE:lookout> --jobs 2
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME corpus.matches_make_corpus
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/make_corpus.py --check)
  set_tests_properties(corpus.bad_input PROPERTIES TIMEOUT 600 PROCESSORS 2)
  # The soak's own NaN check (scripts/soak), on hand-made logs.
  add_test(NAME soak.nan_check
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/soak --self-test)
  # The ETH/UCY converter (docs/recorded-tracks.md) on its built-in sample.
  add_test(NAME scripts.convert_eth_ucy
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/convert_eth_ucy.py --self-test)
  # The tracker-error script reads `lookout inspect`'s text: the door's
  # person is seen for seconds, so it must find steps to compare (it exits 1
  # when it finds none, as a change of that text would make it).
  add_test(NAME scripts.tracker_error
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/tracker_error.py --scenes door --seeds 1
            --lookout $<TARGET_FILE:lookout>)
  set_tests_properties(scripts.tracker_error PROPERTIES
    PASS_REGULAR_EXPRESSION "steps [1-9][0-9]+, position error 0\\.0[0-9]+ m RMS, velocity error 0\\.[0-9]+ m/s RMS")
else()
  add_test(NAME corpus.bad_input COMMAND sh -c "echo 'no python3: cannot run tests/corpus'; exit 77")
  set_tests_properties(corpus.bad_input PROPERTIES SKIP_RETURN_CODE 77)
endif()
