task: hopper
reward: model
reward_file: /work/main/runs/results_hopper/amend_x1.yaml
reward_expression: 4.09807*rootz + 0.518654*rooty + 2.28677*thigh_joint + 2.94671*leg_joint - 0.671682*foot_joint + 2.10731*rootx_vel + 0.420306*rootz_vel + 0.445702*rooty_vel - 0.277383*thigh_joint_vel + 0.589046*leg_joint_vel - 0.772482*foot_joint_vel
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
  recent_return_gt: 274.9857285
  recent_return_learned: -6853.455013
  wall_s: 174.1467777
  eval_episodes: 10
  eval_return_mean: 79.38307295
  eval_return_std: 1.54333476
  eval_returns: [76.81883243, 80.4809733, 80.31660451, 78.62242103, 77.18482207, 80.38798627, 78.87556065, 78.73189133, 82.04827509, 80.36336284]
