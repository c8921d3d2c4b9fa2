task: hopper
reward: ground_truth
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
  recent_return_gt: 1454.396953
  wall_s: 183.7471634
  eval_episodes: 10
  eval_return_mean: 185.3164804
  eval_return_std: 66.67769098
  eval_returns: [201.4716213, 220.1801143, 68.41559366, 231.6471632, 229.4070243, 40.42258668, 203.6922221, 232.1364399, 222.4112383, 203.3808003]
