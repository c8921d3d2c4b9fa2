# IRL profile "standard": the quick recipe for longer, between quick and paper and under 1e6
# env steps per run: 30k + 74 x 5k = 400k env steps (0.8 % of the paper's 5e7).
# docs/RESULTS.md uses it.
# Sections: irl (the outer loop), sac (the inner RL solver), tasks (per-task overrides of both).
# Every key of irl and sac, and what it does: docs/irl.md.
description: "at most 1e6 env steps (issue 11) - 400k env steps, the quick recipe for longer"
irl:
  iterations: 75                 # IRL iterations, >= 1
  learning_rate: 0.2             # step in feature-std units (with precondition), > 0; per task below
  lr_decay: 0.99                 # rate x decay per iteration, (0, 1]
  update: gradient               # gradient (paper's rule) | adam (authors' code)
  precondition: true             # divide the gradient by each term's pooled variance (the
                                 # max-ent Hessian's diagonal): a scale-free step per term
  weight_bound: 0                # |theta_k| * std_k <= bound after every step, >= 0; 0 = unbounded
  rollouts: 4                    # learner trajectories per iteration for mu_a, >= 1
  deterministic_rollouts: false  # false: sampled actions, as the shipped demos were recorded;
                                 # true: the policy's mean action
  fresh_sac_each_iteration: false  # false: one SAC warm-started across iterations, replay
                                   # relabelled; true: a new SAC every iteration (authors' code)
  sac_steps_first: 30000         # SAC env steps of the first iteration, on the initial reward, >= 1
  sac_steps_per_iteration: 5000  # new env steps per later iteration (a reward step every 5k), >= 1
  expert_reset_prob: 0.5         # share of SAC training episodes started from an expert state, [0, 1]
  sac_reset_every: 0             # fresh SAC agent on the kept replay buffer every N iterations, 0 = off
  sac_reset_updates: 0           # gradient updates on the kept buffer after such a reset, >= 0
  gradient_per_state: true       # true: gradient as per-state feature averages; false: raw sums
  expectation: sum               # sum | mean | discounted; must match the selection's expectation
  wasserstein_states: 1000       # W1(expert, learner states) per iteration on this many states (0 = off)
  # seed: the IRL seed (SAC and the run's other random draws). Keep this line without a
  # comment: scripts/ablation and docs/RESULTS.md edit it with sed 's/^  seed: 0$/.../'.
  seed: 0
sac:
  num_envs: 4                    # parallel envs, >= 1
  hidden: [256, 256]             # hidden layer sizes of actor and critics
  gamma: 0.99                    # discount
  batch_size: 256
  lr: 3.0e-4                     # Adam learning rate of actor and critics
  tau: 0.005                     # target-network averaging
  learning_starts: 5000          # env steps before the first update
  updates_per_transition: 0.5    # gradient updates per env transition, >= 0
  buffer_capacity: 400000        # replay buffer size in transitions (here: the whole run)
  terminate_when_unhealthy: false  # Gymnasium's early termination during IRL: true | false
                                   # (authors' code: false; evaluation always has it on)
tasks:                           # per task: the same keys as irl: and sac:, overriding them
  half_cheetah: {irl: {learning_rate: 0.2, lr_decay: 0.99}}
  walker2d:     {irl: {learning_rate: 0.2, lr_decay: 0.99}, sac: {terminate_when_unhealthy: true}}
  hopper:       {irl: {learning_rate: 0.2, lr_decay: 0.99}, sac: {terminate_when_unhealthy: true}}
  # hopper: Gymnasium's termination on during IRL too (authors' code: off); off, a fallen hopper
  # lies for the rest of its episode (docs/irl.md, "Termination during IRL")
  ant:          {irl: {learning_rate: 0.2, lr_decay: 0.99}, sac: {terminate_when_unhealthy: true}}
  # walker2d, ant: termination on as for hopper (a fallen walker or a flipped ant cannot get up)
