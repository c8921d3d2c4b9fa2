task: hopper
reward: ground_truth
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
  episodes: 961
  recent_return_gt: 602.7121114
  wall_s: 593.4999207
  eval_episodes: 10
  eval_return_mean: 567.0873858
  eval_return_std: 5.776864641
  eval_returns: [565.9587958, 573.3870398, 570.0467682, 563.1626883, 568.4142849, 556.2931953, 571.0794388, 567.4228478, 575.7348843, 559.3739146]
