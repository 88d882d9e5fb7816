# The Python package's tests (tests/python/test_*.py), with Debian's pytest
# (python3-pytest), run from the source tree against build/python.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest"
                RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
if(missing)
  add_test(NAME python.pytest
    COMMAND sh -c "echo '${Python3_EXECUTABLE} lacks pytest or numpy (python3-pytest, python3-numpy)'; exit 77")
  set_tests_properties(python.pytest PROPERTIES SKIP_RETURN_CODE 77)
  return()
endif()
add_test(NAME python.pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;LOOKOUT_BINARY_DIR=${PROJECT_BINARY_DIR}"
  TIMEOUT 300
  PROCESSORS 2)
