task: half_cheetah
reward: ground_truth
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
  recent_return_gt: 3613.19344
  wall_s: 617.3611187
  eval_episodes: 10
  eval_return_mean: 3820.454315
  eval_return_std: 120.3541871
  eval_returns: [3652.500326, 4018.918136, 3642.355956, 3809.547809, 3868.911071, 3863.879567, 3735.803248, 3984.67869, 3754.967174, 3872.981177]
