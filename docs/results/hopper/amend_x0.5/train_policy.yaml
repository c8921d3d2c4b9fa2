task: hopper
reward: model
reward_file: /work/main/runs/results_hopper/amend_x0.5.yaml
reward_expression: 4.09807*rootz + 0.518654*rooty + 2.28677*thigh_joint + 2.94671*leg_joint - 0.671682*foot_joint + 1.05366*rootx_vel + 0.420306*rootz_vel + 0.445702*rooty_vel - 0.277383*thigh_joint_vel + 0.589046*leg_joint_vel - 0.772482*foot_joint_vel
profile: /work/main/.ws/src/treward/config/profiles/quick.yaml
steps: 80000
seed: 0
terminate_when_unhealthy: false
max_episode_steps: 1000
sac:
  num_envs: 4
  learning_starts: 5000
  updates_per_transition: 0.5
  buffer_capacity: 200000
  hidden: [256, 256]
  batch_size: 256
  lr: 0.0003
  gamma: 0.99
  tau: 0.005
finished: true
summary:
  env_steps: 80000
  updates: 37502
  episodes: 80
  recent_return_gt: 308.7487665
  recent_return_learned: -1808.11915
  wall_s: 153.4516157
  eval_episodes: 10
  eval_return_mean: 99.95434792
  eval_return_std: 2.362912351
  eval_returns: [96.67430064, 101.2116781, 101.2979965, 96.38141765, 97.52970288, 100.9443706, 100.915684, 98.65669599, 103.777523, 102.1541098]
