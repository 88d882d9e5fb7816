include(GoogleTest)

# One GoogleTest binary per layer, lookout_LAYER_tests, from tests/LAYER/*_test.cpp.
# Tests run from the source tree, so that scenario and map paths read as in the README.
foreach(layer ${LOOKOUT_LAYERS})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  if(NOT sources)
    continue()
  endif()
  file(GLOB helpers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_fixture.cpp)
  add_executable(lookout_${layer}_tests ${sources} ${helpers})
  target_link_libraries(lookout_${layer}_tests PRIVATE lookout_${layer} GTest::gtest_main GTest::gmock nlohmann_json::nlohmann_json)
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
