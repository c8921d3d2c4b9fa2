# HalfCheetah-v4 task file for treward: what differs from the defaults of config/task_template.yaml
# (the template lists every key, its default and its range).

robot:                       # the robot (Gymnasium HalfCheetah-v4; docs/tasks.md)
  model: half_cheetah.xml
  frame_skip: 5              # 5 x 0.01 s: 20 Hz
  observation:
    exclude: [rootx]
  reset: {noise: 0.1, velocity_noise: normal}
  ground_truth: {forward: {joint: rootx}, ctrl_cost_weight: 0.1}   # never unhealthy

# 17 observation dimensions -> 1139 candidate monomials of degree 1..3
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]

selection:
  manual: [rootx_vel, rooty^2, rootz_vel^2]
                             # monomials by state name; used only by mode: manual
                             # (treward select/learn --mode manual). Ground truth: rootx_vel
                             # - 0.1 |a|^2; this list: forward velocity, plus the pitch and
                             # bounce penalties a designer would add against flipping
  num_features: 12           # k (the paper's value)
  box:
    symmetric: false         # the fitted box centred on the states' midrange (the HalfCheetah
                             # results were measured with it)

sac:
  precision: auto            # the SAC update's products in bf16 (fp32 accumulation) where the CPU
                             # has AVX512-BF16, fp32 elsewhere: on HalfCheetah bf16 kept the
                             # return over three IRL seeds (5386 +- 145 against fp32's
                             # 5401 +- 851) at 2.3x the speed; Hopper's did not, so the other
                             # tasks stay at fp32 (docs/RESULTS.md, "The SAC update in bf16")
