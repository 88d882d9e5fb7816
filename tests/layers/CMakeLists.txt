# The layer rule as a build fact (see the top CMakeLists.txt): a source of a
# layer compiles with the headers of the layers it links and fails on any
# other's. Each probe is one source compiled as part of a layer; the tests
# build the probes (they are not part of `all`) and read the compiler's answer.

# A control: perception may include sim (it links it) and itself.
add_library(layer_probe_allowed OBJECT EXCLUDE_FROM_ALL allowed_probe.cpp)
target_link_libraries(layer_probe_allowed PRIVATE lookout_perception)
# perception (floor 3) including planner (floor 4): upward.
add_library(layer_probe_upward OBJECT EXCLUDE_FROM_ALL upward_probe.cpp)
target_link_libraries(layer_probe_upward PRIVATE lookout_perception)
# agents including perception, a layer it does not link.
add_library(layer_probe_unlinked OBJECT EXCLUDE_FROM_ALL unlinked_probe.cpp)
target_link_libraries(layer_probe_unlinked PRIVATE lookout_agents)

# groundtruth (floor 2, the referee) including perception, the detector it
# judges, and agents, beside it on floor 2.
add_library(layer_probe_groundtruth OBJECT EXCLUDE_FROM_ALL groundtruth_probe.cpp)
target_link_libraries(layer_probe_groundtruth PRIVATE lookout_groundtruth)
add_library(layer_probe_groundtruth_beside OBJECT EXCLUDE_FROM_ALL groundtruth_beside_probe.cpp)
target_link_libraries(layer_probe_groundtruth_beside PRIVATE lookout_groundtruth)

set(header_upward lookout/planner/profiles.hpp)
set(header_unlinked lookout/perception/lidar.hpp)
set(header_groundtruth lookout/perception/lidar.hpp)
set(header_groundtruth_beside lookout/agents/crowd.hpp)
foreach(probe allowed upward unlinked groundtruth groundtruth_beside)
  add_test(NAME layers.${probe}
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DTARGET=layer_probe_${probe}
                   -DEXPECT=${probe} "-DHEADER=${header_${probe}}" -P ${CMAKE_CURRENT_SOURCE_DIR}/build_probe.cmake)
  set_tests_properties(layers.${probe} PROPERTIES LABELS layers TIMEOUT 300 RESOURCE_LOCK layer_probes)
endforeach()
