task: half_cheetah
reward: model
reward_file: /work/main/runs/results_half_cheetah/amend_x0.5.yaml
reward_expression: 0.43944*rootz - 0.04874*rooty + 0.271569*bthigh - 0.263098*bshin - 0.242461*bfoot + 0.798715*fthigh + 0.409637*fshin + 0.586454*ffoot + 0.978196*rootx_vel + 0.516862*rootz_vel - 0.809457*rooty_vel + 0.693873*bthigh_vel + 0.578759*bshin_vel - 0.490445*bfoot_vel + 0.740875*fthigh_vel - 0.714513*fshin_vel + 0.681973*ffoot_vel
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
  recent_return_gt: 1550.985507
  recent_return_learned: -111.5343373
  wall_s: 179.1624391
  eval_episodes: 10
  eval_return_mean: 1652.349952
  eval_return_std: 39.04164773
  eval_returns: [1646.750961, 1618.020416, 1584.031093, 1673.559079, 1668.981845, 1693.425058, 1672.950488, 1589.755795, 1693.736422, 1682.288365]
