# Progress of the IRL learner, one message per finished iteration
Header  header
uint32  iteration            # finished iterations (1-based), = revision of the published RewardModel
uint32  iterations           # total iterations configured
float64 grad_norm            # ||mu_e - mu_a|| as used by the update (per-state scale when configured)
float64 return_gt_mean       # mean ground-truth return of the learner's rollouts this iteration
float64 return_gt_std
float64 x_velocity_mean      # mean forward velocity of the rollouts (m/s)
float64 wasserstein          # W1 between expert and rollout states (normalizer units); NaN = not measured
uint64  env_steps            # environment steps so far (all iterations)
float64 wall_time_s          # wall time so far (s)
float64 eta_s                # estimated time to finish (s)
string  expression           # the reward after this iteration
# The verdict without a ground truth (docs/evaluation.md, "The verdict"): this iteration's
# rollout states against the expert demos' states, feature by feature, and episode lengths
string  verdict              # does | does_not | not_measured
string  verdict_summary      # the verdict in words: the largest gap, its limit, the episode lengths
float64 largest_gap          # largest gap of a state feature (W1 over the demos' per-state std); NaN = not measured
string  largest_gap_state    # the state feature of largest_gap
float64 length_ratio         # learner's mean episode length over the demos' (capped at the step limit)
float64 progress_ratio       # distance the learner's base covers per episode over the demos'; NaN = the base does not travel
