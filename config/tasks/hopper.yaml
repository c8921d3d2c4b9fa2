# Hopper-v4 task file for treward: what differs from the defaults of config/task_template.yaml
# (the template lists every key, its default and its range).

robot:                       # the robot (Gymnasium Hopper-v4; docs/tasks.md)
  model: hopper.xml          # found beside this file, else in the model search path (models/)
  frame_skip: 4              # 4 x 0.002 s: 125 Hz
  observation:
    exclude: [rootx]         # every joint but the x position
    velocity_clip: 10
  health:                    # Gymnasium: state_vector[2:] in (-100, 100), z > 0.7, |angle| < 0.2
    bounds:
      - {entries: ["*"], except: [rootx, rootz], low: -100, high: 100}
      - {entries: [rootz], low: 0.7}
      - {entries: [rooty], low: -0.2, high: 0.2}
  reset: {noise: 5.0e-3, velocity_noise: uniform}
  ground_truth: {forward: {joint: rootx}, ctrl_cost_weight: 1.0e-3, healthy_reward: 1.0}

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
