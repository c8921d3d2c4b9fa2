task: half_cheetah
reward: model
reward_file: /work/main/runs/results_half_cheetah/amend_x2.yaml
reward_expression: 0.43944*rootz - 0.04874*rooty + 0.271569*bthigh - 0.263098*bshin - 0.242461*bfoot + 0.798715*fthigh + 0.409637*fshin + 0.586454*ffoot + 3.91279*rootx_vel + 0.516862*rootz_vel - 0.809457*rooty_vel + 0.693873*bthigh_vel + 0.578759*bshin_vel - 0.490445*bfoot_vel + 0.740875*fthigh_vel - 0.714513*fshin_vel + 0.681973*ffoot_vel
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
  recent_return_gt: 2523.236191
  recent_return_learned: -7539.524962
  wall_s: 189.7764194
  eval_episodes: 10
  eval_return_mean: 2796.353212
  eval_return_std: 55.74244612
  eval_returns: [2824.650932, 2812.253235, 2654.1922, 2866.447966, 2802.505133, 2809.705749, 2782.188758, 2841.061313, 2751.841463, 2818.685366]
