# HalfCheetah-v4 task file for treward.
#
# state_names: the observation order of the Gymnasium v4 task (docs/tasks.md).
# selection:   feature selection. Every key, its default and its range: docs/selection.md,
#              "Configuration". A key left out keeps its default; an unknown key is an error.
# Each comment gives what the key does and its accepted values, then the paper's and the
# authors' code's choice (docs/reference.md). Why the shipped values: docs/irl.md.

# 17 observation dimensions -> 1139 candidate monomials of degree 1..3
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]

selection:
  mode: proposed             # proposed (F-test ranking, the paper) | baselines: linear (every state
                             # dimension), random (num_features random candidates), manual (below)
  manual: [rootx_vel, rooty^2, rootz_vel^2]
                             # monomials by state name; used only by mode: manual
                             # (treward select/learn --mode manual). Ground truth: rootx_vel
                             # - 0.1 |a|^2; this list: forward velocity, plus the pitch and
                             # bounce penalties a designer would add against flipping
  max_degree: 3              # candidates: all monomials of degree 1..max_degree (1-8)
  num_features: 12           # k, the number of terms (>= 1). Paper and authors' code: 12
  normalizer: box            # zscore (zero mean, unit std; the paper) | minmax (to [-1, 1]) |
                             # box: every state dimension clipped to a box and mapped to [-1, 1],
                             # so every monomial stays in [-1, 1]; the box is part of the reward
                             # model. Authors' code: minmax for selection, a clip box for the reward
  box:                       # used by normalizer: box
    low: []                  # box bounds in state units, one per dimension; empty: fitted on the
    high: []                 # expert + non-expert states. `treward box --task half_cheetah`
                             # prints the authors'-style box from random-action rollouts
    margin: 1.5              # fitted box: half width x margin about its centre (>= 1)
  ranking:                   # how the proposed mode turns F-scores into terms
    heredity: strong         # strong: a product enters with all its divisors (x*y^2 brings x, y,
                             # x*y, y^2); none: plain top k (the paper)
    max_correlation: 1.0     # skip a candidate correlated (|r|, over trajectories) above this
                             # with a chosen one; (0, 1], 1 = off
  expectation: sum           # feature expectation per trajectory: sum (the paper) | mean |
                             # discounted (authors' code)
  gamma: 0.99                # discount of 'discounted' (divided by the number of states), (0, 1]
  labels: marginal           # marginal: sum_t log P(s_t) (authors' code); joint: the paper's
                             # log P(s1) + sum [log P(s_t,s_t+1) - log P(s_t)] (docs/selection.md)
  kde:
    bandwidth: scott         # scott | silverman | a number > 0; authors' code: silverman
    convention: scipy        # scipy: factor^2 x data covariance; sklearn: scalar h (authors' code)
    max_reference_points: 0  # 0 = exact over all states; N = subsample N reference points
    leave_one_out: false     # true: score each trajectory by a KDE of the other trajectories
                             # (removes the own-kernel dominance); false: all trajectories
  noise:                     # labels of non-expert trajectories
    mode: paper              # paper: uniform in [min, percentile] of expert labels; code: [min, 1.1*min]
    percentile: 10           # upper bound of mode paper, in (0, 100]
    num_trajectories: -1     # -1 = all non-expert trajectories given, else a count; authors' code: 0
  stability:                 # cross-validated ranking; off by default (the paper only mentions
                             # cross-validation); authors' code: on, 10-fold shuffled, seed 42
    enabled: false
    folds: 10                # >= 2
    seed: 42
    threshold: 0.6           # a candidate counts in a fold when F / the fold's max F exceeds this;
                             # authors' code for HalfCheetah: 0.6
  drop_top_outliers: 0       # drop the N highest-log-prob expert trajectories before ranking
                             # (>= 0, 0 = off); authors' code for HalfCheetah: 0
  seed: 0                    # noise labels, initial weights, KDE subsampling
  init_weights: informed     # informed: one feature-matching step from the non-expert states
                             # (needs non-expert trajectories); uniform: Unif[-1, 1] (paper and
                             # code); or a list of num_features numbers
  init_gap: 2.0              # informed: expert minus non-expert reward per state (> 0)
  threads: 0                 # 0 = all cores; results do not depend on it
