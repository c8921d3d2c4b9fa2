task: hopper
reward: model
reward_file: /work/main/runs/results_hopper_standard/amend_x2.yaml
reward_expression: 0.872193*foot_joint + 0.0926271*rootz_vel - 79.0209*foot_joint*rootz_vel + 265.276*rootz + 1.71897*rootz*foot_joint + 0.280297*rootz*rootz_vel - 148.537*rootz*foot_joint*rootz_vel + 531.197*rootx_vel + 432.665*rootz*rootx_vel + 6.82977*foot_joint*rootx_vel + 11.928*rootz*foot_joint*rootx_vel + 128.022*rootz^2
profile: /work/main/.ws/src/treward/config/profiles/standard.yaml
steps: 100000
seed: 0
terminate_when_unhealthy: true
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
  episodes: 942
  recent_return_gt: 370.8609525
  recent_return_learned: 52055.29337
  wall_s: 465.1616857
  eval_episodes: 10
  eval_return_mean: 249.3673288
  eval_return_std: 66.55377023
  eval_returns: [246.1118062, 236.1187939, 249.2683552, 100.9018678, 258.1465234, 246.8766232, 254.4141188, 397.492062, 251.668461, 252.6746766]
