# Ant-v4 task configuration for treward.
#
# Sections: state_names (the observation order of the Gymnasium v4 task) and selection
# (feature selection, see docs/selection.md).
# Other sections (irl:, sac:, ...) are added by their modules.
# Defaults follow the paper's text; each comment names the authors'-code alternative
# (baimukashev/reward-learning), so both variants can be compared.

# 27 observation dimensions -> 4059 candidate monomials of degree 1..3
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]

selection:
  mode: proposed             # proposed (F-test ranking, the paper) | baselines: linear (every state
                             # dimension), random (num_features random candidates), manual (below)
  manual: [torso_vx, torso_z, torso_z^2, torso_qw, torso_vy^2]
                             # used only by mode: manual (treward select/learn --mode manual);
                             # ground truth: torso_vx + 1 while healthy (0.2 <= torso_z <= 1) - 0.5 |a|^2: forward
                             # velocity, a height band, uprightness (qw), sideways-drift penalty
  max_degree: 3              # candidates: all monomials of degree 1..3 of the normalized state
  num_features: 20           # k: the paper's value for Ant-v4 (authors' code: n_selected = 20)
  normalizer: box            # bounded features (docs/irl.md): every dimension clipped to a box and
                             # mapped to [-1, 1]. paper: zscore; authors' code: minmax + a clip box
  box:                       # fitted on the expert + non-expert states (low/high empty)
    low: []
    high: []
    margin: 1.5
    symmetric: true          # centred on 0 (h = 1.5 x max |s|): z keeps the state's sign, so a
                             # standing robot has its forward velocity z = 0 and its height is > 0;
                             # a data-centred box puts the expert's mean speed at z = 0 instead
  ranking:
    heredity: strong         # a product enters with all its divisors; none: plain top k (paper)
    max_correlation: 1.0     # 1 = off
    expectation: mean        # rank on per-state means (mu_e stays the sum, as expectation: below):
                             # 19 of the 150 demos end early, their labels follow the length (r 0.999)
                             # and summed terms positive on every state rank first; on means
                             # torso_vx and torso_z are selected (docs/RESULTS.md, Ant). same = as
                             # expectation:; paper and authors' code rank on mu's own form
  expectation: sum           # paper: sum over the trajectory; options: mean; authors' code: discounted
                             # (must match the IRL profile's irl.expectation; with termination on
                             # during IRL the sum carries the episode's length, docs/irl.md)
  gamma: 0.99                # discount of 'discounted' (divided by the number of states), code: 0.99
  labels: marginal           # marginal: sum_t log P(s_t) (authors' code); joint: the paper's
                             # log P(s1) + sum [log P(s_t,s_t+1) - log P(s_t)] (docs/selection.md)
  kde:
    bandwidth: scott         # scott | silverman | a number; authors' code: silverman
    convention: scipy        # scipy: factor^2 x data covariance; authors' code: sklearn (scalar h)
    max_reference_points: 0  # 0 = exact over all states; N = subsample N reference points
  noise:                     # labels of non-expert trajectories
    mode: paper              # paper: uniform in [min, 10th percentile] of expert labels; code: [min, 1.1*min]
    percentile: 10
    num_trajectories: -1     # -1 = all non-expert trajectories given; authors' code: 20
  stability:                 # off by default (the paper only mentions cross-validation);
                             # authors' code: on, 10-fold shuffled CV with seed 42
    enabled: false
    folds: 10
    seed: 42
    threshold: 0.6           # authors' code for Ant-v4: 0.6
  drop_top_outliers: 0       # drop the N highest-log-prob expert trajectories; authors' code: yes (20),
                             # off here: on the Ant bag (ranked on sums) it moves torso_vx from rank
                             # 104 to 42, still outside k = 20 (docs/RESULTS.md, Ant); IRL with it
                             # not run
  drop_side: highest         # which end drop_top_* drops: highest | lowest (the authors' code drops
                             # the 20 lowest on Ant, with summed labels the demos that end early)
  seed: 0                    # noise labels, initial weights, KDE subsampling
  init_weights: informed     # informed: one feature-matching step from the non-expert states;
                             # uniform: Unif[-1, 1] (paper and code); or a list of num_features numbers
  init_gap: 2.0              # informed: expert minus non-expert reward per state
  threads: 0                 # 0 = all cores
