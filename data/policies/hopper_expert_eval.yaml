task: hopper
env_steps: 150000
updates: 145004
eval_episodes: 10
return_mean: 2204.36
return_std: 583.117
returns: [2294.04, 2056.67, 1584.62, 1557.02, 3191.76, 1664.27, 2079.27, 2588.79, 3201.32, 1825.87]
