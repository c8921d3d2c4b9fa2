task: half_cheetah
reward: model
reward_file: /tmp/x/runs/std_s0/reward.yaml
reward_expression: 61.7204*rootx_vel - 1.91488*rooty_vel + 1.02543*ffoot_vel - 27.3258*rootx_vel*rooty_vel - 52.4608*rootx_vel*ffoot_vel - 37.9148*rooty_vel*ffoot_vel - 74.7089*rootx_vel*rooty_vel*ffoot_vel - 7.28447*ffoot + 15.1411*ffoot*rootx_vel + 53.3474*rootx_vel^2 - 0.604526*ffoot*rootx_vel^2 + 156.816*rootx_vel^3
profile: /work/main/.ws/src/treward/config/profiles/quick.yaml
steps: 300000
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
  env_steps: 300000
  updates: 147502
  episodes: 300
  recent_return_gt: 4927.227877
  recent_return_learned: 38884.55151
  wall_s: 1719.761624
  eval_episodes: 10
  eval_return_mean: 5300.137145
  eval_return_std: 106.8278067
  eval_returns: [5412.423931, 5138.485378, 5425.884684, 5406.083346, 5182.820963, 5272.316136, 5368.305671, 5395.125716, 5205.814326, 5194.1113]
