# Progress of one run of a sweep (treward sweep), published by its sweep_worker on the head's
# progress topic.
Header  header
string  run            # <task>/<mode>/seed_<n>
string  machine        # the machine entry the worker runs on
string  state          # starting | recording | learning | evaluating | delivering | done | failed
uint32  iteration      # finished iterations
uint32  iterations     # iterations of the run
float64 return_gt_mean # the learner rollouts' ground-truth return of the last iteration (NaN before one)
float64 eta_s          # estimated seconds to the end of the learning (NaN = unknown)
string  message        # the last line of the run's log, or why it failed
