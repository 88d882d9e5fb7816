# See CMakeLists.txt. Fails with the step's output at the first step that fails.
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${code}):\n${out}${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(installed bin/lookout include/lookout/planner/profiles.hpp include/lookout/sim/geometry.hpp
                  lib/cmake/lookout/lookoutConfig.cmake lib/cmake/lookout/lookoutConfigVersion.cmake
                  share/lookout/scenarios/library/door.yaml share/lookout/scenarios/maps/office.yaml)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "the install has no ${installed}")
  endif()
endforeach()

# The host: its own planner, registered as "carrot", on the installed door.
step("configuring examples/cpp against the install"
     ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/cpp -B ${WORK_DIR}/example -DCMAKE_PREFIX_PATH=${prefix}
     -DCMAKE_BUILD_TYPE=Release)
step("building examples/cpp" ${CMAKE_COMMAND} --build ${WORK_DIR}/example -j2)
step("carrot_door" ${WORK_DIR}/example/carrot_door)
foreach(expected [["planner": "carrot"]] [["reached_goal": true]] [["end_reason": "goal"]])
  string(FIND "${step_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "carrot_door's summary lacks ${expected}:\n${step_output}")
  endif()
endforeach()

# The installed program on the installed scenario, run from elsewhere.
step("the installed lookout" ${prefix}/bin/lookout run ${prefix}/share/lookout/scenarios/library/door.yaml
     --out ${WORK_DIR}/door --planner simple)
if(NOT EXISTS ${WORK_DIR}/door/summary.json)
  message(FATAL_ERROR "the installed lookout wrote no summary.json")
endif()
message(STATUS "installed, consumed and run: ${prefix}")
