lookout_layer(apps PUBLIC lookout_experiments CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
add_executable(lookout main.cpp)
target_link_libraries(lookout PRIVATE lookout_apps)
set_target_properties(lookout PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
