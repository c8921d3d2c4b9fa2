# IRL profile "standard": between quick and paper, at most 1e6 env steps per run (issue 11):
# the quick recipe for longer, 30k + 74 x 5k = 400k env steps (0.8 % of the paper's 5e7), about
# 35 minutes on one core of the 2-core machine. Measured in docs/irl.md and docs/RESULTS.md.
description: "at most 1e6 env steps (issue 11) - 400k env steps, the quick recipe for longer"
irl:
  iterations: 75
  learning_rate: 0.2             # step in feature-std units (with precondition); per task below
  lr_decay: 0.99
  update: gradient               # gradient (paper's rule) | adam (authors' code)
  precondition: true             # divide the gradient by each term's pooled variance (the
                                 # max-ent Hessian's diagonal): a scale-free step per term
  weight_bound: 0                # |theta_k| * std_k <= bound; 0 = unbounded
  rollouts: 4                    # learner trajectories per iteration for mu_a
  deterministic_rollouts: false  # sampled actions, as the shipped demos were recorded
  fresh_sac_each_iteration: false
  sac_steps_first: 30000         # warm start on the initial (informed) reward
  sac_steps_per_iteration: 5000  # new env steps per later iteration: a reward step every 5k
  expert_reset_prob: 0.5         # SAC training episodes start from an expert state half the time
  sac_reset_every: 0             # fresh SAC agent on the kept replay buffer every N iterations
  sac_reset_updates: 0
  gradient_per_state: true
  expectation: sum
  wasserstein_states: 1000       # W1(expert, learner states) per iteration on this many states (0 = off)
  seed: 1
sac:
  num_envs: 4
  hidden: [256, 256]
  gamma: 0.99
  batch_size: 256
  lr: 3.0e-4
  tau: 0.005
  learning_starts: 5000
  updates_per_transition: 0.5
  buffer_capacity: 400000
  terminate_when_unhealthy: false
tasks:
  half_cheetah: {irl: {learning_rate: 0.2, lr_decay: 0.99}}
  walker2d:     {irl: {learning_rate: 0.2, lr_decay: 0.99}, sac: {terminate_when_unhealthy: true}}
  hopper:       {irl: {learning_rate: 0.2, lr_decay: 0.99}, sac: {terminate_when_unhealthy: true}}
  # hopper: Gymnasium's termination on during IRL too (authors' code: off); off, a fallen hopper
  # lies for the rest of its episode and the learner never gets up on this budget (docs/irl.md)
  ant: {irl: {expert_reset_prob: 0.5, learning_rate: 0.2, lr_decay: 0.99}, sac: {action_penalty: 0.5, terminate_when_unhealthy: true, updates_per_transition: 0.5}}
  # walker2d, ant: termination on as for hopper (a fallen walker or a flipped ant cannot get up)
# Pinned on 2026-12-24 (ant block): config/tasks/ant.yaml, which a profile's top-level keys do not
# override, has since changed; this block keeps the settings the runs here used (settings.yaml).
