lookout_layer(groundtruth PUBLIC lookout_sim)
