task: half_cheetah
reward: model
reward_file: /work/main/runs/results_half_cheetah/irl_proposed/reward.yaml
reward_expression: -0.499375*ffoot*bshin_vel*ffoot_vel - 0.0413949*bfoot*fshin*rootx_vel - 0.0284807*ffoot*bfoot_vel*ffoot_vel + 0.457396*fshin*rootx_vel^2 - 0.0691916*rootz*bthigh*fthigh - 0.361548*rootx_vel*bfoot_vel*fshin_vel + 0.513829*bthigh*rootx_vel^2 + 0.561106*fshin*rootx_vel*rooty_vel + 0.00981578*rootx_vel*bshin_vel*ffoot_vel + 0.574376*bthigh_vel*fshin_vel^2 - 0.762065*bthigh*bshin*bthigh_vel + 0.629783*ffoot*rootx_vel*fshin_vel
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
  recent_return_gt: -1528.879077
  recent_return_learned: 38421.58935
  wall_s: 176.0949163
  eval_episodes: 10
  eval_return_mean: -1887.485142
  eval_return_std: 100.664392
  eval_returns: [-1798.138255, -1869.595373, -1863.124097, -2034.062004, -1830.087528, -1727.951226, -1797.787441, -1927.546867, -1991.9776, -2034.581034]
