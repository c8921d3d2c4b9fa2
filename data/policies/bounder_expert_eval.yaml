task: examples/robots/bounder_description/config/bounder.yaml
env_steps: 200000
updates: 195004
eval_episodes: 10
return_mean: 3729.92
return_std: 60.3318
returns: [3710.02, 3719.93, 3773.36, 3726.91, 3706.79, 3655.9, 3634.95, 3820.06, 3717.87, 3833.38]
