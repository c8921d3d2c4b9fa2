task: half_cheetah
reward: model
reward_file: /work/main/runs/results_half_cheetah_standard/amend_x2.yaml
reward_expression: 123.441*rootx_vel - 1.91488*rooty_vel + 1.02543*ffoot_vel - 27.3258*rootx_vel*rooty_vel - 52.4608*rootx_vel*ffoot_vel - 37.9148*rooty_vel*ffoot_vel - 74.7089*rootx_vel*rooty_vel*ffoot_vel - 7.28447*ffoot + 15.1411*ffoot*rootx_vel + 53.3474*rootx_vel^2 - 0.604526*ffoot*rootx_vel^2 + 156.816*rootx_vel^3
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
  recent_return_gt: 3099.234143
  recent_return_learned: 10472.57929
  wall_s: 572.2709021
  eval_episodes: 10
  eval_return_mean: 3338.788739
  eval_return_std: 18.82641229
  eval_returns: [3317.125948, 3324.332158, 3336.075221, 3355.368009, 3348.887956, 3310.314852, 3333.268317, 3374.253545, 3331.367922, 3356.893459]
