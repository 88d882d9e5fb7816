lookout_layer(agents PUBLIC lookout_sim)
