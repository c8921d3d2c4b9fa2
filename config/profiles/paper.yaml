# IRL profile "paper": the training hyper-parameters of the paper's appendix (docs/reference.md),
# with the authors' fresh SAC per iteration. Budget: 50 iterations x 1e6 SAC steps = 5e7 env
# steps per run. Lower sac_steps_per_iteration for a shorter run; `quick` and `standard` are
# the short budgets (docs/irl.md, "Profiles").
# Sections: irl (the outer loop), sac (the inner RL solver), tasks (per-task overrides of both).
# Every key of irl and sac, and what it does: docs/irl.md.
description: appendix table of the paper (50 iterations, 1e6 RL steps each, 4 envs)
irl:
  iterations: 50                 # IRL iterations, >= 1 ("Number of iterations")
  learning_rate: 0.05            # reward step size, > 0; per task below ("Learning rate")
  lr_decay: 0.985                # rate x decay per iteration, (0, 1]; per task below ("Learning decay")
  update: gradient               # gradient: theta += lr * (mu_e - mu_a) (paper text) | adam (authors' code)
  rollouts: 10                   # learner trajectories per iteration for mu_a, >= 1 (paper: 10 test trajectories)
  deterministic_rollouts: true   # true: the policy's mean action; false: sampled actions
  fresh_sac_each_iteration: true # true: a new SAC trained from scratch every iteration (authors);
                                 # false: one SAC warm-started across iterations, replay relabelled
  sac_steps_first: 1000000       # SAC env steps of the first iteration, >= 1 ("RL timestep" 1e6)
  sac_steps_per_iteration: 1000000  # SAC env steps of each later iteration, >= 1
  gradient_per_state: true       # true: gradient as per-state feature averages; false: raw sums
                                 # (docs/irl.md, "Gradient scale")
  precondition: false            # the paper's plain gradient step (the recipe: true)
  expert_reset_prob: 0           # SAC episodes start from the task's reset only (the recipe: 0.5)
                                 # (paper: sum)
  wasserstein_states: 1000        # W1(expert, learner states) per iteration on this many states (0 = off)
  keep: last                     # the reward and policy a run leaves: the paper's last iteration's
                                 # (the recipe: verdict, the iteration its policy check judges best)
  check_episodes: 0              # no per-iteration policy check (the recipe: 8 deterministic episodes)
  # seed: the IRL seed (SAC and the run's other random draws). Keep this line without a
  # comment: scripts/ablation and docs/RESULTS.md edit it with sed 's/^  seed: 0$/.../'.
  seed: 0
sac:
  num_envs: 4                    # parallel envs, >= 1 ("Number of parallel envs")
  hidden: [256, 256]             # hidden layer sizes of actor and critics ("Number of nodes (MLP)")
  gamma: 0.99                    # discount ("Discount factor")
  batch_size: 256                # per task below ("Batch size")
  lr: 3.0e-4                     # Adam learning rate of actor and critics (SB3 default)
  tau: 0.005                     # target-network averaging (SB3 default)
  learning_starts: 10000         # env steps before the first update (authors' Hopper run)
  updates_per_transition: 0.25   # gradient updates per env transition, >= 0 (SB3 with 4 envs,
                                 # train_freq 1, gradient_steps 1)
  buffer_capacity: 1000000       # replay buffer size in transitions
  terminate_when_unhealthy: false  # Gymnasium's early termination during IRL: true | false
                                   # (authors: false; evaluation always has it on)
induction:
  every: 0                       # the paper's reward: the selection's terms only, no feature induction

tasks:                           # per task: the same keys as irl: and sac:, overriding them and
                                 # the task file (the authors keep termination off during IRL)
  half_cheetah: {irl: {learning_rate: 0.05, lr_decay: 0.985}, sac: {batch_size: 1024}}
  walker2d:     {irl: {learning_rate: 0.03, lr_decay: 0.99},  sac: {batch_size: 256, terminate_when_unhealthy: false}}
  hopper:       {irl: {learning_rate: 0.05, lr_decay: 0.99},  sac: {batch_size: 512, terminate_when_unhealthy: false}}
  ant:          {irl: {learning_rate: 0.03, lr_decay: 0.985}, sac: {batch_size: 256, terminate_when_unhealthy: false}}
