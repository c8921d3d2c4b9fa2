task: half_cheetah
reward: model
reward_file: /work/main/runs/results_half_cheetah/amend_x1.yaml
reward_expression: 0.43944*rootz - 0.04874*rooty + 0.271569*bthigh - 0.263098*bshin - 0.242461*bfoot + 0.798715*fthigh + 0.409637*fshin + 0.586454*ffoot + 1.95639*rootx_vel + 0.516862*rootz_vel - 0.809457*rooty_vel + 0.693873*bthigh_vel + 0.578759*bshin_vel - 0.490445*bfoot_vel + 0.740875*fthigh_vel - 0.714513*fshin_vel + 0.681973*ffoot_vel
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
  recent_return_gt: 2595.287761
  recent_return_learned: -2620.731732
  wall_s: 223.1868333
  eval_episodes: 10
  eval_return_mean: 2671.800278
  eval_return_std: 66.50381604
  eval_returns: [2621.917878, 2756.352502, 2644.548749, 2687.445601, 2721.978291, 2555.178572, 2600.203092, 2640.298403, 2727.182468, 2762.897225]
