# HalfCheetah-v4 task configuration for treward.
#
# Sections: state_names (the observation order of the Gymnasium v4 task) and selection
# (feature selection, see docs/selection.md).
# Other sections (irl:, sac:, ...) are added by their modules.
# Defaults follow the paper's text; each comment names the authors'-code alternative
# (baimukashev/reward-learning), so both variants can be compared.

# 17 observation dimensions -> 1139 candidate monomials of degree 1..3
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]

selection:
  mode: proposed             # proposed (F-test ranking, the paper) | baselines: linear (every state
                             # dimension), random (num_features random candidates), manual (below)
  manual: [rootx_vel, rooty^2, rootz_vel^2]
                             # used only by mode: manual (treward select/learn --mode manual);
                             # ground truth: rootx_vel - 0.1 |a|^2 (control-free here: forward velocity, plus pitch
                             # and bounce penalties a designer would add against flipping)
  max_degree: 3              # candidates: all monomials of degree 1..3 of the normalized state
  num_features: 12           # k: the paper's value for HalfCheetah-v4 (authors' code: n_selected = 12)
  normalizer: box            # bounded features (docs/irl.md, ablation): every state dimension is
                             # clipped to a box and mapped to [-1, 1], so every monomial stays in
                             # [-1, 1]; the box is part of the reward model. paper: zscore (zero
                             # mean / unit std); authors' code: minmax for selection, a clip box
                             # for the reward
  box:                       # normalizer: box. low/high (state units, one per dimension) given
                             # here, or empty: fitted on the expert + non-expert states, half
                             # width x margin. `treward box --task half_cheetah` prints the
                             # authors'-style box from random-action rollouts (measured worse
                             # here: it saturates rootx_vel for the expert, docs/irl.md)
    low: []
    high: []
    margin: 1.5
  ranking:                   # how the proposed mode turns F-scores into terms
    heredity: strong         # strong: a product enters with all its divisors (x*y^2 brings x, y,
                             # x*y, y^2), so rootx_vel itself is in; none: plain top k (paper)
    max_correlation: 1.0     # skip a candidate correlated (|r|, over trajectories) above this
                             # with a chosen one; 1 = off
  expectation: sum           # paper: sum over the trajectory; options: mean; authors' code: discounted
  gamma: 0.99                # discount of 'discounted' (divided by the number of states), code: 0.99
  labels: marginal           # marginal: sum_t log P(s_t) (authors' code); joint: the paper's
                             # log P(s1) + sum [log P(s_t,s_t+1) - log P(s_t)], whose labels run
                             # against typicality in 34 dimensions (docs/selection.md)
  kde:
    bandwidth: scott         # scott | silverman | a number; authors' code: silverman
    convention: scipy        # scipy: factor^2 x data covariance; authors' code: sklearn (scalar h)
    max_reference_points: 0  # 0 = exact over all states; N = subsample N reference points
    leave_one_out: false     # true: score each trajectory by a KDE of the other trajectories
                             # (removes the own-kernel dominance; changes the selection away
                             # from rootx_vel on this demo, docs/irl.md)
  noise:                     # labels of non-expert trajectories
    mode: paper              # paper: uniform in [min, 10th percentile] of expert labels; code: [min, 1.1*min]
    percentile: 10
    num_trajectories: -1     # -1 = all non-expert trajectories given; authors' code: 0
  stability:                 # off by default (the paper only mentions cross-validation);
                             # authors' code: on, 10-fold shuffled CV with seed 42
    enabled: false
    folds: 10
    seed: 42
    threshold: 0.6           # authors' code for HalfCheetah-v4: 0.6
  drop_top_outliers: 0       # drop the N highest-log-prob expert trajectories; authors' code: no
  seed: 0                    # noise labels, initial weights, KDE subsampling
  init_weights: informed     # informed: one feature-matching step from the non-expert states
                             # (needs non-expert trajectories); uniform: Unif[-1, 1] (paper and
                             # code); or a list of num_features numbers
  init_gap: 2.0              # informed: expert minus non-expert reward per state
  threads: 0                 # 0 = all cores
