lookout_layer(experiments PUBLIC lookout_render lookout_groundtruth PRIVATE yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
