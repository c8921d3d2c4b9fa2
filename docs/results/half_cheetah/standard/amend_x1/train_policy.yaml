task: half_cheetah
reward: model
reward_file: /work/main/runs/results_half_cheetah_standard/amend_x1.yaml
reward_expression: 61.7204*rootx_vel - 1.91488*rooty_vel + 1.02543*ffoot_vel - 27.3258*rootx_vel*rooty_vel - 52.4608*rootx_vel*ffoot_vel - 37.9148*rooty_vel*ffoot_vel - 74.7089*rootx_vel*rooty_vel*ffoot_vel - 7.28447*ffoot + 15.1411*ffoot*rootx_vel + 53.3474*rootx_vel^2 - 0.604526*ffoot*rootx_vel^2 + 156.816*rootx_vel^3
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
  recent_return_gt: 2202.269408
  recent_return_learned: 683.5457379
  wall_s: 500.8795963
  eval_episodes: 10
  eval_return_mean: 2439.915933
  eval_return_std: 702.7444495
  eval_returns: [2308.462385, 2919.700517, 3016.584323, 2864.896335, 1034.002628, 2242.765921, 2951.787123, 2901.86377, 2924.317787, 1234.778541]
