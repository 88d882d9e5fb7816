lookout_layer(perception PUBLIC lookout_sim)
