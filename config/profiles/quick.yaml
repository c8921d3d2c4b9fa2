# IRL profile "quick": a budget that finishes `./scripts/demo` (selection + IRL) in at most 15
# minutes on a 2-core machine and still yields a reward that makes the learner run forward on
# the shipped HalfCheetah demo. SAC is warm-started across iterations and its replay buffer is
# relabelled with the new weights after every update (treward's default), so each iteration only
# adds sac_steps_per_iteration new env steps.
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
