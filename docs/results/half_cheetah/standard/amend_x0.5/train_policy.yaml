task: half_cheetah
reward: model
reward_file: /work/main/runs/results_half_cheetah_standard/amend_x0.5.yaml
reward_expression: 30.8602*rootx_vel - 1.91488*rooty_vel + 1.02543*ffoot_vel - 27.3258*rootx_vel*rooty_vel - 52.4608*rootx_vel*ffoot_vel - 37.9148*rooty_vel*ffoot_vel - 74.7089*rootx_vel*rooty_vel*ffoot_vel - 7.28447*ffoot + 15.1411*ffoot*rootx_vel + 53.3474*rootx_vel^2 - 0.604526*ffoot*rootx_vel^2 + 156.816*rootx_vel^3
profile: /work/main/.ws/src/treward/config/profiles/standard.yaml
steps: 100000
seed: 0
terminate_when_unhealthy: false
max_episode_steps: 1000
sac:
  num_envs: 4
  learning_starts: 5000
  updates_per_transition: 0.5
  buffer_capacity: 400000
  hidden: [256, 256]
  batch_size: 256
  lr: 0.0003
  gamma: 0.99
  tau: 0.005
finished: true
summary:
  env_steps: 100000
  updates: 47502
  episodes: 100
  recent_return_gt: 2466.948627
  recent_return_learned: 4139.014616
  wall_s: 872.4102416
  eval_episodes: 10
  eval_return_mean: 2358.955435
  eval_return_std: 741.5011368
  eval_returns: [2896.914745, 3000.216978, 2952.00808, 1289.68285, 2921.802718, 2866.682681, 2749.093799, 818.1544635, 1985.460005, 2109.538035]
