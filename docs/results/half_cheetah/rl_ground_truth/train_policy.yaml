task: half_cheetah
reward: ground_truth
profile: /work/main/.ws/src/treward/config/profiles/quick.yaml
steps: 100000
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
  env_steps: 100000
  updates: 47502
  episodes: 100
  recent_return_gt: 3053.490141
  wall_s: 196.9968168
  eval_episodes: 10
  eval_return_mean: 3426.485432
  eval_return_std: 135.5124646
  eval_returns: [3394.263256, 3480.830813, 3268.322852, 3480.211298, 3558.376959, 3533.584415, 3315.436596, 3309.994535, 3679.246521, 3244.587073]
