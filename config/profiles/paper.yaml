# IRL profile "paper": the hyper-parameter table of the paper's appendix (Baimukashev et al.,
# CoRL 2024, Table "Training hyperparameters"), with the authors' per-epoch fresh SAC.
# Budget: 50 iterations x 1e6 SAC steps = 5e7 env steps per task: days on a 2-core machine.
# Use it on a workstation, or lower sac_steps_per_iteration; `quick` is the 15-minute budget.
description: appendix table of the paper (50 iterations, 1e6 RL steps each, 4 envs)
irl:
  iterations: 50                 # "Number of iterations"
  learning_rate: 0.05            # per task below ("Learning rate")
  lr_decay: 0.985                # per task below ("Learning decay")
  update: gradient               # paper text: theta += lr * (mu_e - mu_a); `adam` = authors' code
  rollouts: 10                   # N learner trajectories per iteration (paper: 10 test trajectories)
  deterministic_rollouts: true
  fresh_sac_each_iteration: true # authors: a new SAC trained from scratch every iteration
  sac_steps_first: 1000000       # "RL timestep" 1e6
  sac_steps_per_iteration: 1000000
  gradient_per_state: true       # gradient as per-state feature averages (see docs/irl.md)
  expectation: sum               # must match the selection's expectation (paper: sum)
  wasserstein_states: 1000        # W1(expert, learner states) per iteration on this many states (0 = off)
  seed: 0
sac:
  num_envs: 4                    # "Number of parallel envs"
  hidden: [256, 256]             # "Number of nodes (MLP)"
  gamma: 0.99                    # "Discount factor"
  batch_size: 256                # per task below ("Batch size")
  lr: 3.0e-4                     # SB3 default
  tau: 0.005                     # SB3 default
  learning_starts: 10000         # authors' Hopper run
  updates_per_transition: 0.25   # SB3 with 4 envs, train_freq 1, gradient_steps 1
  buffer_capacity: 1000000
  terminate_when_unhealthy: false  # authors: early termination off during IRL
tasks:
  half_cheetah: {irl: {learning_rate: 0.05, lr_decay: 0.985}, sac: {batch_size: 1024}}
  walker2d:     {irl: {learning_rate: 0.03, lr_decay: 0.99},  sac: {batch_size: 256}}
  hopper:       {irl: {learning_rate: 0.05, lr_decay: 0.99},  sac: {batch_size: 512}}
  ant:          {irl: {learning_rate: 0.03, lr_decay: 0.985}, sac: {batch_size: 256}}
