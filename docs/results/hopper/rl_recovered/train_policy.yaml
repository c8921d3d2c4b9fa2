task: hopper
reward: model
reward_file: /work/main/runs/results_hopper/irl_proposed/reward.yaml
reward_expression: -0.964517*foot_joint*rootz_vel + 1.05245*rootz*foot_joint_vel + 0.333794*rootz_vel*foot_joint_vel^2 - 0.561684*foot_joint*foot_joint_vel^2 + 0.186829*thigh_joint_vel^2*foot_joint_vel - 0.284131*foot_joint*rootz_vel*foot_joint_vel + 0.0196885*foot_joint*leg_joint_vel*foot_joint_vel + 0.126976*rootz_vel^2*foot_joint_vel + 0.151172*rootz_vel^2*thigh_joint_vel + 0.0549237*rootz_vel*thigh_joint_vel*foot_joint_vel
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
  recent_return_gt: 123.8262616
  recent_return_learned: 1030.318274
  wall_s: 181.0040601
  eval_episodes: 10
  eval_return_mean: 5.957644043
  eval_return_std: 0.03168686964
  eval_returns: [5.992322941, 5.951620929, 5.895399296, 5.965953619, 5.937528036, 6.004993049, 5.979027351, 5.977026429, 5.921016101, 5.951552684]
