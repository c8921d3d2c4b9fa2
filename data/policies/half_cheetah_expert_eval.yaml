task: half_cheetah
env_steps: 250000
updates: 245004
eval_episodes: 10
return_mean: 5598.37
return_std: 53.479
returns: [5653.5, 5619.85, 5546.56, 5546.1, 5571.61, 5576.98, 5547.66, 5556.31, 5683.48, 5681.59]
