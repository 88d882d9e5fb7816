lookout_layer(planner PUBLIC lookout_perception NLopt::nlopt)
