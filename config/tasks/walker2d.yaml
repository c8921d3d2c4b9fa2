# Walker2d-v4 task configuration for treward.
#
# Sections: state_names (the observation order of the Gymnasium v4 task) and selection
# (feature selection, see docs/selection.md).
# Other sections (irl:, sac:, ...) are added by their modules.
# Defaults follow the paper's text; each comment names the authors'-code alternative
# (baimukashev/reward-learning), so both variants can be compared.

# 17 observation dimensions -> 1139 candidate monomials of degree 1..3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]

selection:
  mode: proposed             # proposed (F-test ranking, the paper) | baselines: linear (every state
                             # dimension), random (num_features random candidates), manual (below)
  manual: [rootx_vel, rootz, rootz^2, rooty^2]
                             # used only by mode: manual (treward select/learn --mode manual);
                             # ground truth: rootx_vel + 1 while healthy (0.8 < rootz < 2, |rooty| < 1) - 1e-3 |a|^2:
                             # forward velocity, a height band (rootz, rootz^2), pitch penalty
  max_degree: 3              # candidates: all monomials of degree 1..3 of the normalized state
  num_features: 16           # k: the paper's value for Walker2d-v4 (authors' code: n_selected = 16)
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
    num_trajectories: -1     # -1 = all non-expert trajectories given; authors' code: 50
  stability:                 # off by default (the paper only mentions cross-validation);
                             # authors' code: on, 10-fold shuffled CV with seed 42
    enabled: false
    folds: 10
    seed: 42
    threshold: 0.3           # authors' code for Walker2d-v4: 0.3
  drop_top_outliers: 0       # drop the N highest-log-prob expert trajectories (a count); authors' code: 20
  drop_top_fraction: 0.1333  # the same as a share of the experts given: the authors' 20 of 150, on a
                             # bag of any size (round(0.1333 x n); 0 = off). On the shipped expert's
                             # bag it brings rootz into the 16 terms: learner 1617 / 1657 / 1207 (IRL
                             # seeds 0-2) instead of 157 / 379; on the earlier expert's bag it gave 337
                             # instead of 1570. The ranking is a near-tie (docs/RESULTS.md, Walker2d)
  seed: 0                    # noise labels, initial weights, KDE subsampling
  init_weights: informed     # informed: one feature-matching step from the non-expert states;
                             # uniform: Unif[-1, 1] (paper and code); or a list of num_features numbers
  init_gap: 2.0              # informed: expert minus non-expert reward per state
  threads: 0                 # 0 = all cores
