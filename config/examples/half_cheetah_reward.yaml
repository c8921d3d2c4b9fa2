# Example transparent reward for HalfCheetah: the reward printed in the paper's results section
# (Baimukashev et al., CoRL 2024), 12 monomials of the normalized 17-dim state:
#
#   R = (1.59 - 0.03 s0 + 0.57 s11 - 0.06 s16 + 0.21 s0^2 + 0.21 s0 s11) s8
#       + (0.31 s1 - 0.38 s2 - 0.83 s0 s2) s6 - 1.24 s9^2 + 1.03 s10^2 s5 + 0.57 s1 s3
#
# with s_i the i-th normalized state (s8 = rootx_vel, the forward velocity).
# The paper does not publish the normalization statistics it used, so the normalizer below is
# the identity (z = s): weights and monomials are the paper's, the absolute scale is not.
# Use it to try /reward and amend_weights before learning anything:
#   roslaunch treward serve_reward.launch
#   rostopic pub -1 /state treward/State "{episode: 0, step: 0, data: [0,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0]}"
#
# Format (what treward writes and reads):
#   task, revision, state_names (one per dimension), normalizer.offset/scale (z = (s-offset)/scale),
#   terms: weight plus index/power (0-based state indices, strictly increasing, powers >= 1);
#   expr is informative and must match index/power when given (a term may give only expr).
task: half_cheetah
revision: 0
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot,
              rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel,
              fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale:  [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
terms:
  - {expr: rootx_vel,                 weight:  1.59, index: [8],        power: [1]}     # s8
  - {expr: rootz*rootx_vel,           weight: -0.03, index: [0, 8],     power: [1, 1]}  # s0 s8
  - {expr: rootx_vel*bthigh_vel,      weight:  0.57, index: [8, 11],    power: [1, 1]}  # s8 s11
  - {expr: rootx_vel*ffoot_vel,       weight: -0.06, index: [8, 16],    power: [1, 1]}  # s8 s16
  - {expr: rootz^2*rootx_vel,         weight:  0.21, index: [0, 8],     power: [2, 1]}  # s0^2 s8
  - {expr: rootz*rootx_vel*bthigh_vel, weight: 0.21, index: [0, 8, 11], power: [1, 1, 1]}  # s0 s8 s11
  - {expr: rooty*fshin,               weight:  0.31, index: [1, 6],     power: [1, 1]}  # s1 s6
  - {expr: bthigh*fshin,              weight: -0.38, index: [2, 6],     power: [1, 1]}  # s2 s6
  - {expr: rootz*bthigh*fshin,        weight: -0.83, index: [0, 2, 6],  power: [1, 1, 1]}  # s0 s2 s6
  - {expr: rootz_vel^2,               weight: -1.24, index: [9],        power: [2]}     # s9^2
  - {expr: fthigh*rooty_vel^2,        weight:  1.03, index: [5, 10],    power: [1, 2]}  # s10^2 s5
  - {expr: rooty*bshin,               weight:  0.57, index: [1, 3],     power: [1, 1]}  # s1 s3
