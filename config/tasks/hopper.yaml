# Hopper-v4 task file for treward: what differs from the defaults of config/task_template.yaml
# (the template lists every key, its default and its range).

# 11 observation dimensions -> 363 candidate monomials of degree 1..3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]

selection:
  manual: [rootx_vel, rootz, rooty^2, rooty_vel^2]
                             # monomials by state name; used only by mode: manual
                             # (treward select/learn --mode manual). Ground truth: rootx_vel
                             # + 1 while healthy (rootz > 0.7, |rooty| < 0.2) - 1e-3 |a|^2;
                             # this list: forward velocity, torso height, pitch and pitch-rate
                             # penalties
  num_features: 12           # k (paper: 10; with strong heredity a product brings its
                             # divisors, so k also bounds how many products fit; docs/irl.md)

irl:
  lr_decay: 0.99             # the reward step decays slower than a short profile's
sac:
  terminate_when_unhealthy: true  # Gymnasium's termination on during IRL (authors' code: off):
                                  # a fallen hopper cannot get up (docs/irl.md)
