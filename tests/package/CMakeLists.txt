# The package as a host uses it: install into a temporary prefix, build the
# consumer of examples/cpp/ against it with find_package(lookout REQUIRED),
# run it on the installed built-in door scenario, and run the installed
# `lookout` outside the source tree. A second test configures Lookout for use
# only (tests and benchmarks off) and checks that neither GoogleTest nor
# Google Benchmark was looked for.
add_test(NAME package.install_and_consume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consume -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
add_test(NAME package.configure_for_use
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/for_use -P ${CMAKE_CURRENT_SOURCE_DIR}/configure_for_use.cmake)
set_tests_properties(package.install_and_consume package.configure_for_use PROPERTIES LABELS package TIMEOUT 600)
