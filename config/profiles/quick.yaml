# IRL profile "quick": the budget of `./scripts/demo`, 30k + 29 x 5k = 175k env steps (0.35 % of
# the paper's 5e7).
#
# A profile is a budget. Everything else has its default (the shipped recipe, listed with every
# key in docs/irl.md, "Profiles"), and what a task needs is in its task file (config/tasks/).
# A profile may set any key of irl: and sac:, extend another (`base: standard`), and hold
# per-task values in tasks.<task>: (they override the task file).
description: 15-minute budget, small frequent reward steps over a warm-started SAC
irl:
  iterations: 30                 # IRL iterations (>= 1), one reward step each
  sac_steps_first: 30000         # env steps of the first iteration, on the initial reward (>= 1)
  sac_steps_per_iteration: 5000  # new env steps of each later iteration (>= 1)
  lr_decay: 0.985                # the reward step x decay per iteration, (0, 1]: faster for the
                                 # shorter run (a task file may set its own)
sac:
  buffer_capacity: 200000        # replay transitions kept (>= 1)
