lookout_layer(experiments PUBLIC lookout_render PRIVATE yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
