# IRL profile "quick": a budget that finishes `./scripts/demo` (selection + IRL) in at most 15
# minutes on a 2-core machine (195k env steps, 0.4 % of the paper's 5e7). What it yields on the
# shipped HalfCheetah demo is measured in docs/RESULTS.md; with 12 iterations the learner does
# not yet run forward (docs/irl.md). SAC is warm-started across iterations and its replay buffer
# is relabelled with the new weights after every update (treward's default), so each iteration
# only adds sac_steps_per_iteration new env steps.
description: 15-minute budget with relabelled replay (warm-started SAC)
irl:
  iterations: 12
  learning_rate: 0.05            # paper's HalfCheetah value; per task below
  lr_decay: 0.985
  update: gradient
  rollouts: 4                    # learner trajectories per iteration for mu_a
  deterministic_rollouts: true
  fresh_sac_each_iteration: false
  sac_steps_first: 30000         # warm start on the initial reward
  sac_steps_per_iteration: 15000 # new env steps per later iteration
  gradient_per_state: true
  expectation: sum
  wasserstein_states: 1000        # W1(expert, learner states) per iteration on this many states (0 = off)
  seed: 0
sac:
  num_envs: 4
  hidden: [256, 256]
  gamma: 0.99
  batch_size: 256
  lr: 3.0e-4
  tau: 0.005
  learning_starts: 5000
  updates_per_transition: 0.5
  buffer_capacity: 200000
  terminate_when_unhealthy: false
tasks:
  half_cheetah: {irl: {learning_rate: 0.05, lr_decay: 0.985}}
  walker2d:     {irl: {learning_rate: 0.03, lr_decay: 0.99}}
  hopper:       {irl: {learning_rate: 0.05, lr_decay: 0.99}}
  ant:          {irl: {learning_rate: 0.03, lr_decay: 0.985}}
