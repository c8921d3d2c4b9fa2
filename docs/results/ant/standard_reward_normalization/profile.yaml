description: "standard (400k), SAC trains on the learned reward divided by its std on the expert states"
base: standard
sac: {reward_normalization: expert_std}
