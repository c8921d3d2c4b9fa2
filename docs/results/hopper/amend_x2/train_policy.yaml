task: hopper
reward: model
reward_file: /work/main/runs/results_hopper/amend_x2.yaml
reward_expression: 4.09807*rootz + 0.518654*rooty + 2.28677*thigh_joint + 2.94671*leg_joint - 0.671682*foot_joint + 4.21463*rootx_vel + 0.420306*rootz_vel + 0.445702*rooty_vel - 0.277383*thigh_joint_vel + 0.589046*leg_joint_vel - 0.772482*foot_joint_vel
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
  recent_return_gt: 250.1508461
  recent_return_learned: -16412.26523
  wall_s: 151.5139606
  eval_episodes: 10
  eval_return_mean: 70.87050178
  eval_return_std: 1.543321549
  eval_returns: [68.19612258, 72.07449444, 71.81521741, 69.91889937, 70.29019471, 69.98969021, 70.07361253, 70.22531462, 73.9718729, 72.14959901]
