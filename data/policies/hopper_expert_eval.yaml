task: hopper
env_steps: 300000
updates: 295004
eval_episodes: 10
return_mean: 2637.61
return_std: 646.386
returns: [2020.16, 3337.64, 3060.51, 3350.17, 2112.51, 1946.27, 3353.96, 1900.09, 2011.27, 3283.51]
