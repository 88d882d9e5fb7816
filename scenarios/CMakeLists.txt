lookout_layer(scenarios PUBLIC lookout_planner lookout_agents PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
