# Walker2d-v4 task file for treward: what differs from the defaults of config/task_template.yaml
# (the template lists every key, its default and its range).

robot:                       # the robot (Gymnasium Walker2d-v4; docs/tasks.md)
  model: walker2d.xml
  frame_skip: 4              # 125 Hz
  observation:
    exclude: [rootx]
    velocity_clip: 10
  health:                    # Gymnasium: 0.8 < z < 2, -1 < angle < 1
    bounds:
      - {entries: [rootz], low: 0.8, high: 2.0}
      - {entries: [rooty], low: -1.0, high: 1.0}
    demos: drop              # expert demos in which the walker falls are left out
  reset: {noise: 5.0e-3, velocity_noise: uniform}
  ground_truth: {forward: {joint: rootx}, ctrl_cost_weight: 1.0e-3, healthy_reward: 1.0}

# 17 observation dimensions -> 1139 candidate monomials of degree 1..3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]

selection:
  manual: [rootx_vel, rootz, rootz^2, rooty^2]
                             # monomials by state name; used only by mode: manual
                             # (treward select/learn --mode manual). Ground truth: rootx_vel
                             # + 1 while healthy (0.8 < rootz < 2, |rooty| < 1) - 1e-3 |a|^2;
                             # this list: forward velocity, a height band (rootz, rootz^2),
                             # pitch penalty
  num_features: 16           # k (the paper's value)
  drop_top_fraction: 0.1333  # drop the 20 of 150 most typical expert demos before ranking (the
                             # authors' rule for Walker2d, as a share: any bag size); the
                             # ranking it changes is a near-tie (docs/RESULTS.md, Walker2d)
  stability:
    threshold: 0.3           # the authors' Walker2d threshold, when stability is enabled

irl:
  lr_decay: 0.99             # the reward step decays slower than a short profile's
sac:
  terminate_when_unhealthy: true  # Gymnasium's termination on during IRL (authors' code: off):
                                  # a fallen walker cannot get up
