lookout_layer(scenarios PUBLIC lookout_planner PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
