lookout_layer(sim PUBLIC Eigen3::Eigen PRIVATE box2d::box2d PNG::PNG yaml-cpp)
