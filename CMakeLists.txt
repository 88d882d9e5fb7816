cmake_minimum_required(VERSION 3.16)
project(lookout VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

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
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

enable_testing()

# One library per layer, lowest first (see ../shared/DESIGN.md, "Layers").
# lookout_layer(NAME PUBLIC deps... PRIVATE deps...) builds lookout_NAME from
# NAME/*.cpp (main.cpp excepted); each layer's CMakeLists.txt calls it once.
#
# The layer rule is a build fact: headers are included as "NAME/file.hpp",
# and each layer's target exposes only its own folder, through
# build/include/NAME/NAME (a link to the source folder), never the project
# root. A layer sees another's headers only by linking it, so an include of a
# layer it does not link (one above it, or beside it) does not compile;
# tests/layers/ checks that it does not.
function(lookout_layer name)
  cmake_parse_arguments(arg "" "" "PUBLIC;PRIVATE" ${ARGN})
  set(exposed ${PROJECT_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${exposed})
  if(NOT EXISTS ${exposed}/${name})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${name} ${exposed}/${name} SYMBOLIC)
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX ".*/main\\.cpp$")
  if(sources)
    add_library(lookout_${name} ${sources})
    target_include_directories(lookout_${name} PUBLIC ${exposed})
    target_link_libraries(lookout_${name} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
  else()  # a layer that has only headers so far
    add_library(lookout_${name} INTERFACE)
    target_include_directories(lookout_${name} INTERFACE ${exposed})
    target_link_libraries(lookout_${name} INTERFACE ${arg_PUBLIC} ${arg_PRIVATE})
  endif()
endfunction()

set(LOOKOUT_LAYERS sim agents groundtruth perception planner scenarios render experiments apps)
foreach(layer ${LOOKOUT_LAYERS})
  add_subdirectory(${layer})
endforeach()
add_subdirectory(tests)
add_subdirectory(tests/layers)
add_subdirectory(bench)
if(LOOKOUT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
