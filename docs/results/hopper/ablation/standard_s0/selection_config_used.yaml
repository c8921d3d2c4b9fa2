# Hopper-v4 task configuration for treward.
#
# Sections: state_names (the observation order of the Gymnasium v4 task) and selection
# (feature selection, see docs/selection.md).
# Other sections (irl:, sac:, ...) are added by their modules.
# Defaults follow the paper's text; each comment names the authors'-code alternative
# (baimukashev/reward-learning), so both variants can be compared.

# 11 observation dimensions -> 363 candidate monomials of degree 1..3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]

selection:
  mode: proposed             # proposed (F-test ranking, the paper) | baselines: linear (every state
                             # dimension), random (num_features random candidates), manual (below)
  manual: [rootx_vel, rootz, rooty^2, rooty_vel^2]
                             # used only by mode: manual (treward select/learn --mode manual);
                             # ground truth: rootx_vel + 1 while healthy (rootz > 0.7, |rooty| < 0.2) - 1e-3 |a|^2:
                             # forward velocity, torso height, pitch and pitch-rate penalties
  max_degree: 3              # candidates: all monomials of degree 1..3 of the normalized state
  num_features: 12           # k: the paper's value for Hopper-v4 (authors' code: n_selected = 10)
  box:
    low: [-2.4074, -0.2929, -2.2701, -1.4356, -1.4287, -7.9587, -8.0448, -7.6717, -10.1955, -15.0000, -15.0000]
    high: [2.4074, 0.2929, 2.2701, 1.4356, 1.4287, 7.9587, 8.0448, 7.6717, 10.1955, 15.0000, 15.0000]
  normalizer: box         # paper: zero mean / unit std; authors' code: minmax (to [-1, 1])
  expectation: sum           # paper: sum over the trajectory; options: mean; authors' code: discounted
  gamma: 0.99                # discount of 'discounted' (divided by the number of states), code: 0.99
  labels: marginal              # paper: log P(s1) + sum [log P(s_t,s_t+1) - log P(s_t)]; code: marginal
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
    threshold: 0.6           # authors' code for Hopper-v4: 0.6
  ranking: {heredity: strong, max_correlation: 1.0}
  drop_top_outliers: 0       # drop the N highest-log-prob expert trajectories; authors' code: no
  seed: 0                    # noise labels, initial weights, KDE subsampling
  init_weights: informed      # Unif[-1, 1] (paper and code), or a list of num_features numbers
  threads: 0                 # 0 = all cores
