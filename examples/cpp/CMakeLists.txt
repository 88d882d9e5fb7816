# A host program built against an installed Lookout:
#   cmake --install build --prefix P
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=P
#   cmake --build build-example && build-example/carrot_door
# It registers its own local planner (carrot_planner.*) as the profile
# "carrot" and runs the built-in door scenario with it.
cmake_minimum_required(VERSION 3.16)
project(lookout_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(lookout 0.1 REQUIRED)

add_executable(carrot_door carrot_door.cpp carrot_planner.cpp)
target_link_libraries(carrot_door PRIVATE lookout::scenarios)
target_compile_options(carrot_door PRIVATE -Wall -Wextra)
target_compile_definitions(carrot_door PRIVATE LOOKOUT_SCENARIO_DIR="${LOOKOUT_SCENARIO_DIR}")
