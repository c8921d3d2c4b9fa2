# Experiment profile: the quick budget (30k + 29 x 5k = 175k env steps) spent on 30 iterations
# of 5000 steps with the authors' Adam update (gradient clipped to [-1, 1]) at learning rate 0.1.
# Not a recommended setting; docs/irl.md ("Before the ablation") has what it was for.
# Every key: see config/profiles/quick.yaml and docs/irl.md.
description: quick budget, Adam update, 30 shorter iterations (experiment of docs/irl.md)
irl:
  iterations: 30
  learning_rate: 0.1
  lr_decay: 0.985
  update: adam                   # gradient (paper's rule) | adam (authors' code)
  rollouts: 4                    # learner trajectories per iteration for mu_a
  deterministic_rollouts: true
  fresh_sac_each_iteration: false
  sac_steps_first: 30000         # SAC env steps of the first iteration, on the initial reward
  sac_steps_per_iteration: 5000  # new env steps per later iteration
  gradient_per_state: true
  precondition: false            # the paper's plain gradient step (the recipe: true)
  expert_reset_prob: 0           # SAC episodes start from the task's reset only (the recipe: 0.5)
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
  half_cheetah: {irl: {learning_rate: 0.1, lr_decay: 0.985}}
  walker2d:     {irl: {learning_rate: 0.03, lr_decay: 0.99}}
  hopper:       {irl: {learning_rate: 0.05, lr_decay: 0.99}}
  ant:          {irl: {learning_rate: 0.03, lr_decay: 0.985}}
