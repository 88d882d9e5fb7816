# Builds one layer probe and checks the compiler's answer:
#   EXPECT=allowed   the probe compiles;
#   any other EXPECT  it fails on HEADER not being found (upward:
#   planner/profiles.hpp, unlinked: perception/lidar.hpp, groundtruth:
#   perception/lidar.hpp from the referee, groundtruth_beside: agents/crowd.hpp).
# Any other failure (a broken build) fails the test too.
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(EXPECT STREQUAL "allowed")
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "the allowed probe did not compile:\n${all}")
  endif()
  return()
endif()
set(header "${HEADER}")
if(code EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled: a layer reached headers it must not see")
endif()
string(FIND "${all}" "${header}: No such file or directory" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${TARGET} failed, but not on ${header}:\n${all}")
endif()
message(STATUS "${TARGET}: ${header} is out of reach, as it must be")
