# Hopper-v4 task file for treward.
#
# state_names: the observation order of the Gymnasium v4 task (docs/tasks.md).
# selection:   feature selection. Every key, its default and its range: docs/selection.md,
#              "Configuration". A key left out keeps its default; an unknown key is an error.
# Each comment gives what the key does and its accepted values, then the paper's and the
# authors' code's choice (docs/reference.md). Why the shipped values: docs/irl.md, Hopper ablation.

# 11 observation dimensions -> 363 candidate monomials of degree 1..3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]

selection:
  mode: proposed             # proposed (F-test ranking, the paper) | baselines: linear (every state
                             # dimension), random (num_features random candidates), manual (below)
  manual: [rootx_vel, rootz, rooty^2, rooty_vel^2]
                             # monomials by state name; used only by mode: manual
                             # (treward select/learn --mode manual). Ground truth: rootx_vel
                             # + 1 while healthy (rootz > 0.7, |rooty| < 0.2) - 1e-3 |a|^2;
                             # this list: forward velocity, torso height, pitch and pitch-rate
                             # penalties
  max_degree: 3              # candidates: all monomials of degree 1..max_degree (1-8)
  num_features: 12           # k, the number of terms (>= 1). Paper and authors' code: 10. With
                             # strong heredity a product brings its divisors, so k also bounds
                             # how many products fit (docs/irl.md, Hopper ablation)
  normalizer: box            # zscore (zero mean, unit std; the paper) | minmax (to [-1, 1]) |
                             # box: every dimension clipped to a box and mapped to [-1, 1].
                             # Authors' code: minmax for selection, a clip box for the reward
  box:                       # used by normalizer: box
    low: []                  # box bounds in state units, one per dimension; empty: fitted on the
    high: []                 # expert + non-expert states
    margin: 1.5              # fitted box: half width x margin (>= 1)
    symmetric: true          # true: the fitted box is centred on 0 (h = margin x max |s|), so z
                             # keeps the state's sign: a standing hopper has rootx_vel z = 0 and
                             # the height rootz is > 0. false: centred on the data, which puts
                             # the expert's mean speed at z = 0
  ranking:
    heredity: strong         # strong: a product enters with all its divisors; none: plain top k
                             # (the paper)
    max_correlation: 1.0     # skip a candidate correlated above this with a chosen one; (0, 1],
                             # 1 = off
  expectation: sum           # feature expectation per trajectory: sum (the paper) | mean |
                             # discounted (authors' code). Must match the IRL profile's
                             # irl.expectation; with termination on during IRL the sum carries
                             # the episode's length (docs/irl.md)
  gamma: 0.99                # discount of 'discounted' (divided by the number of states), (0, 1]
  labels: marginal           # marginal: sum_t log P(s_t) (authors' code); joint: the paper's
                             # log P(s1) + sum [log P(s_t,s_t+1) - log P(s_t)] (docs/selection.md)
  kde:
    bandwidth: scott         # scott | silverman | a number > 0; authors' code: silverman
    convention: scipy        # scipy: factor^2 x data covariance; sklearn: scalar h (authors' code)
    max_reference_points: 0  # 0 = exact over all states; N = subsample N reference points
  noise:                     # labels of non-expert trajectories
    mode: paper              # paper: uniform in [min, percentile] of expert labels; code: [min, 1.1*min]
    percentile: 10           # upper bound of mode paper, in (0, 100]
    num_trajectories: -1     # -1 = all non-expert trajectories given, else a count; authors' code: 20
  stability:                 # cross-validated ranking; off by default (the paper only mentions
                             # cross-validation); authors' code: on, 10-fold shuffled, seed 42
    enabled: false
    folds: 10                # >= 2
    seed: 42
    threshold: 0.6           # a candidate counts in a fold when F / the fold's max F exceeds this;
                             # authors' code for Hopper: 0.6
  drop_top_outliers: 0       # drop the N highest-log-prob expert trajectories before ranking
                             # (>= 0, 0 = off); authors' code for Hopper: 0
  seed: 0                    # noise labels, initial weights, KDE subsampling
  init_weights: informed     # informed: one feature-matching step from the non-expert states;
                             # uniform: Unif[-1, 1] (paper and code); or a list of num_features numbers
  init_gap: 2.0              # informed: expert minus non-expert reward per state (> 0)
  threads: 0                 # 0 = all cores; results do not depend on it
