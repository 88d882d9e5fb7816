cmake_minimum_required(VERSION 3.16)
project(lookout VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# The layers are static libraries that a shared object (the Python module, a
# host's plugin) may link too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# What a build for use needs is the libraries and the `lookout` program; the
# tests and benchmarks (GoogleTest, Google Benchmark) are on by default only
# when Lookout is the top-level project, not under a host's add_subdirectory.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(lookout_top_level ON)
else()
  set(lookout_top_level OFF)
endif()
option(LOOKOUT_BUILD_TESTS "Build the tests (needs GoogleTest)" ${lookout_top_level})
option(LOOKOUT_BUILD_BENCHMARKS "Build the benchmarks of bench/ (needs Google Benchmark)" ${lookout_top_level})

# A second build for reliability (scripts/sanitize, scripts/fuzz), never the
# default one: AddressSanitizer and UndefinedBehaviorSanitizer on every
# object, and with LOOKOUT_FUZZ (clang) libFuzzer's coverage too, so that the
# same objects serve the sanitized tests and the fuzz targets.
option(LOOKOUT_SANITIZE "Build with ASan and UBSan" OFF)
option(LOOKOUT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies LOOKOUT_SANITIZE)" OFF)
if(LOOKOUT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LOOKOUT_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  set(LOOKOUT_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(LOOKOUT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Debian packages, installed by scripts/setup.
find_package(box2d REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(NLopt REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft cairo-svg cairo-pdf cairo-png)
if(LOOKOUT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(LOOKOUT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# The Python module (python/): on when pybind11 (Debian's pybind11-dev) and
# Python's headers are found, and never a reason for the configure to fail;
# off by default in a sanitized build, whose module no unsanitized python3
# could load. Debian's /usr/bin/python3 is the one its pybind11 and
# python3-numpy serve, so it is preferred to whatever python3 comes first on
# PATH (a pyenv shim).
set(lookout_python_default OFF)
if(NOT LOOKOUT_SANITIZE AND (NOT DEFINED LOOKOUT_BUILD_PYTHON OR LOOKOUT_BUILD_PYTHON))
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 of the module and the tests")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_Development.Module_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    set(lookout_python_default ON)
  endif()
endif()
option(LOOKOUT_BUILD_PYTHON "Build the Python module lookout (needs pybind11-dev, python3-dev)" ${lookout_python_default})
if(LOOKOUT_BUILD_PYTHON AND NOT pybind11_FOUND)
  message(WARNING "LOOKOUT_BUILD_PYTHON is on but pybind11 or Python's headers were not found: "
                  "the Python module is not built (scripts/setup installs pybind11-dev and python3-dev)")
  set(LOOKOUT_BUILD_PYTHON OFF)
endif()

# One library per layer, lowest first (see ../shared/DESIGN.md, "Layers").
# lookout_layer(NAME PUBLIC deps... PRIVATE deps...) builds lookout_NAME
# (lookout::NAME, installed and exported as such) from NAME/*.cpp (main.cpp
# excepted); each layer's CMakeLists.txt calls it once.
#
# The layer rule is a build fact: headers are included as
# "lookout/NAME/file.hpp", and each layer's target exposes only its own
# folder, through build/include/NAME/lookout/NAME (a link to the source
# folder), never the project root. A layer sees another's headers only by
# linking it, so an include of a layer it does not link (one above it, or
# beside it) does not compile; tests/layers/ checks that it does not.
# Installed, the headers keep the same names under include/lookout/NAME/.
include(GNUInstallDirs)
set(LOOKOUT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/lookout)
function(lookout_layer name)
  cmake_parse_arguments(arg "" "" "PUBLIC;PRIVATE" ${ARGN})
  set(exposed ${PROJECT_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${exposed}/lookout)
  if(NOT EXISTS ${exposed}/lookout/${name})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${name} ${exposed}/lookout/${name} SYMBOLIC)
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX ".*/main\\.cpp$")
  set(includes $<BUILD_INTERFACE:${exposed}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(sources)
    add_library(lookout_${name} ${sources})
    target_include_directories(lookout_${name} PUBLIC ${includes})
    target_link_libraries(lookout_${name} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
  else()  # a layer that has only headers so far
    add_library(lookout_${name} INTERFACE)
    target_include_directories(lookout_${name} INTERFACE ${includes})
    target_link_libraries(lookout_${name} INTERFACE ${arg_PUBLIC} ${arg_PRIVATE})
  endif()
  set_target_properties(lookout_${name} PROPERTIES EXPORT_NAME ${name})
  add_library(lookout::${name} ALIAS lookout_${name})
  install(TARGETS lookout_${name} EXPORT lookoutTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${name}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lookout/${name}
          FILES_MATCHING PATTERN "*.hpp")
endfunction()

set(LOOKOUT_LAYERS sim agents groundtruth perception planner scenarios render experiments apps)
foreach(layer ${LOOKOUT_LAYERS})
  add_subdirectory(${layer})
endforeach()

# lookout::lookout: every layer at once, for a host that does not pick.
add_library(lookout_all INTERFACE)
target_link_libraries(lookout_all INTERFACE lookout_apps)
set_target_properties(lookout_all PROPERTIES EXPORT_NAME lookout)
add_library(lookout::lookout ALIAS lookout_all)

# The package: `cmake --install build --prefix P` gives P/bin/lookout, the
# headers under P/include/lookout/, the libraries, the built-in scenarios
# under P/share/lookout/scenarios/ and P/lib/cmake/lookout/ for a host's
# find_package(lookout), which sets LOOKOUT_SCENARIO_DIR to them.
install(TARGETS lookout_all EXPORT lookoutTargets)
install(TARGETS lookout RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scenarios/library scenarios/maps scenarios/tracks DESTINATION ${CMAKE_INSTALL_DATADIR}/lookout/scenarios)
install(EXPORT lookoutTargets NAMESPACE lookout:: DESTINATION ${LOOKOUT_CMAKE_DIR})
include(CMakePackageConfigHelpers)
set(LOOKOUT_SCENARIO_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/lookout/scenarios)
configure_package_config_file(apps/lookoutConfig.cmake.in ${PROJECT_BINARY_DIR}/lookoutConfig.cmake
                              INSTALL_DESTINATION ${LOOKOUT_CMAKE_DIR}
                              PATH_VARS LOOKOUT_SCENARIO_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lookoutConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/lookoutConfig.cmake ${PROJECT_BINARY_DIR}/lookoutConfigVersion.cmake
        DESTINATION ${LOOKOUT_CMAKE_DIR})

if(LOOKOUT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(LOOKOUT_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(tests/layers)
  add_subdirectory(tests/package)
  if(LOOKOUT_BUILD_PYTHON)
    add_subdirectory(tests/python)
  endif()
endif()
if(LOOKOUT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(LOOKOUT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
