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
  num_features: 12           # k. paper and authors' code: 10. With strong heredity a product
                             # brings its divisors, so 10 terms hold only the two best products;
                             # 12 lets the next (rootz*foot_joint*rootx_vel, with rootx_vel and
                             # rootz*rootx_vel) in (docs/irl.md, Hopper ablation)
  normalizer: box            # bounded features (docs/irl.md): every dimension clipped to a box and
                             # mapped to [-1, 1]. paper: zscore; authors' code: minmax + a clip box
  box:                       # fitted on the expert + non-expert states (low/high empty)
    low: []
    high: []
    margin: 1.5
    symmetric: true          # centred on 0 (h = 1.5 x max |s|): z keeps the state's sign, so a
                             # standing hopper has rootx_vel z = 0 and the height rootz is > 0;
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
    num_trajectories: -1     # -1 = all non-expert trajectories given; authors' code: 20
  stability:                 # off by default (the paper only mentions cross-validation);
                             # authors' code: on, 10-fold shuffled CV with seed 42
    enabled: false
    folds: 10
    seed: 42
    threshold: 0.6           # authors' code for Hopper-v4: 0.6
  drop_top_outliers: 0       # drop the N highest-log-prob expert trajectories; authors' code: no
  seed: 0                    # noise labels, initial weights, KDE subsampling
  init_weights: informed     # informed: one feature-matching step from the non-expert states;
                             # uniform: Unif[-1, 1] (paper and code); or a list of num_features numbers
  init_gap: 2.0              # informed: expert minus non-expert reward per state
  threads: 0                 # 0 = all cores
