# The cells of the results tables that pool several IRL runs (one configuration, several IRL
# seeds). scripts/runs_table.py writes each cell's mean +- std over the runs' mean returns, the
# worst run and every run's figure into docs/results_cells.md (between the cells-table markers), from
# the run directories listed here; a cell whose runs disagree in task or env steps is refused.
# A run directory is relative to docs/results/. Every run is also a row of the "Every run" table.
- cell: HalfCheetah, proposed, standard (400k), shipped bag
  runs: [half_cheetah/standard/irl_proposed, half_cheetah/ablation/standard_s1, half_cheetah/standard_seed2/irl_proposed]
- cell: Hopper, proposed, standard (400k), the Hopper bag
  runs: [hopper/ablation/standard_s0, hopper/standard/irl_proposed, hopper/standard_seed2/irl_proposed]
- cell: Walker2d, proposed, standard (400k), shipped bag (20 of 150 dropped)
  runs: [walker2d/standard/irl_proposed, walker2d/standard_seed1/irl_proposed, walker2d/standard_seed2/irl_proposed]
- cell: Walker2d, proposed, standard (400k), shipped bag, no demos dropped
  runs: [walker2d/standard_no_drop/irl_proposed, walker2d/standard_no_drop_seed1/irl_proposed]
- cell: Ant, proposed (ranked on per-state means), standard (400k)
  runs: [ant/standard_ranking_mean/irl_proposed, ant/standard_seed1/irl_proposed]
- cell: Ant, proposed, standard (400k), action penalty 0.5 (a prior on the learner)
  runs: [ant/standard_action_penalty_0.5/irl_proposed, ant/standard_action_penalty_0.5_seed1/irl_proposed]
- cell: Walker2d, proposed, long (1e6), shipped bag (20 of 150 dropped)
  runs: [walker2d/long/irl_proposed, walker2d/long_seed1/irl_proposed, walker2d/long_seed2/irl_proposed]
- cell: HalfCheetah, proposed, long (1e6), shipped bag
  runs: [half_cheetah/long/irl_proposed, half_cheetah/long_seed1/irl_proposed, half_cheetah/long_seed2/irl_proposed]
- cell: Ant, ground-truth reference, standard (400k), Ant's task schedule (1 update per env step, no expert resets)
  runs: [ant/ground_truth_task_schedule/seed0, ant/ground_truth_task_schedule/seed1]
- cell: strider (your own robot), proposed, standard (400k), its robot bags
  runs: [strider/standard/irl_proposed, strider/standard_seed1/irl_proposed, strider/standard_seed2/irl_proposed]
- cell: Hopper, proposed + feature induction (trajectory gap), standard (400k), the Hopper bag
  runs: [hopper/standard_induction_trajectory/irl_proposed, hopper/standard_induction_trajectory_seed1/irl_proposed, hopper/standard_induction_trajectory_seed2/irl_proposed]
- cell: Walker2d, proposed + feature induction (trajectory gap), standard (400k), shipped bag (20 of 150 dropped)
  runs: [walker2d/standard_induction_trajectory/irl_proposed, walker2d/standard_induction_trajectory_seed1/irl_proposed, walker2d/standard_induction_trajectory_seed2/irl_proposed]
- cell: HalfCheetah, proposed + feature induction (trajectory gap), standard (400k), the shipped bag
  runs: [half_cheetah/standard_induction_trajectory/irl_proposed, half_cheetah/standard_induction_trajectory_seed1/irl_proposed, half_cheetah/standard_induction_trajectory_seed2/irl_proposed]
- cell: HalfCheetah, proposed, standard (400k), SAC update in bf16 (sac.precision bf16, 2 threads)
  runs: [half_cheetah/standard_bf16/irl_proposed, half_cheetah/standard_bf16_seed1/irl_proposed, half_cheetah/standard_bf16_seed2/irl_proposed]
- cell: Hopper, proposed, standard (400k), SAC update in bf16 (sac.precision bf16, 2 threads)
  runs: [hopper/standard_bf16/irl_proposed, hopper/standard_bf16_seed1/irl_proposed, hopper/standard_bf16_seed2/irl_proposed]
- cell: Ant, proposed + feature induction (trajectory gap), standard (400k), Ant's task schedule
  runs: [ant/standard_induction_trajectory/irl_proposed, ant/standard_induction_trajectory_seed1/irl_proposed]
- cell: Ant, proposed + feature induction (trajectory gap) + action penalty 0.5 (a prior on the learner), standard (400k), Ant's task schedule
  runs: [ant/standard_induction_trajectory_action_penalty_0.5/irl_proposed, ant/standard_induction_trajectory_action_penalty_0.5_seed1/irl_proposed, ant/standard_induction_trajectory_action_penalty_0.5_seed2/irl_proposed]
- cell: Ant, proposed + feature induction (trajectory gap) + action penalty 4 (a prior on the learner), standard (400k), Ant's task schedule
  runs: [ant/standard_induction_trajectory_action_penalty_4/irl_proposed, ant/standard_induction_trajectory_action_penalty_4_seed1/irl_proposed]
- cell: Ant, proposed + feature induction (trajectory gap) + action penalty 8 (a prior on the learner), standard (400k), Ant's task schedule
  runs: [ant/standard_induction_trajectory_action_penalty_8/irl_proposed, ant/standard_induction_trajectory_action_penalty_8_seed1/irl_proposed, ant/standard_induction_trajectory_action_penalty_8_seed2/irl_proposed]
- cell: Ant, proposed + feature induction (trajectory gap, max_added 12) + action penalty 8 (a prior on the learner), standard (400k), Ant's task schedule
  runs: [ant/standard_induction_trajectory_action_penalty_8_max_added_12/irl_proposed, ant/standard_induction_trajectory_action_penalty_8_max_added_12_seed1/irl_proposed, ant/standard_induction_trajectory_action_penalty_8_max_added_12_seed2/irl_proposed]
- cell: Ant, proposed, long (1e6), Ant's task file (its SAC schedule, induction with the trajectory gap, action penalty 8); IRL seeds 1 and 2 extend their 400k runs (--resume --profile long)
  runs: [ant/long_task_file/irl_proposed, ant/long_task_file_seed1/irl_proposed, ant/long_task_file_seed2/irl_proposed]
- cell: Walker2d, proposed + feature induction (trajectory gap), long (1e6), shipped bag (20 of 150 dropped); IRL seeds 1 and 2 extend their 400k runs (--resume --profile long)
  runs: [walker2d/long_induction_trajectory/irl_proposed, walker2d/long_induction_trajectory_seed1/irl_proposed, walker2d/long_induction_trajectory_seed2/irl_proposed]
- cell: Walker2d, proposed, long (1e6), shipped bag, the falling demos left out (robot.health.demos drop, the task file since 2026-12-24)
  runs: [walker2d/long_drop_unhealthy/irl_proposed, walker2d/long_drop_unhealthy_seed1/irl_proposed, walker2d/long_drop_unhealthy_seed2/irl_proposed]
- cell: Walker2d, proposed, long (1e6), shipped bag, the falling demos left out, irl.expert_reset_prob 0 (IRL seeds 0 and 1; seed 0 extends its 400k run; seed 2 stopped at iteration 60)
  runs: [walker2d/long_drop_unhealthy_expert_reset_0/irl_proposed, walker2d/long_drop_unhealthy_expert_reset_0_seed1/irl_proposed]
- cell: Walker2d, proposed, long (1e6), shipped bag, the falling demos left out, sac.target_entropy -12 (SAC's default -6)
  runs: [walker2d/long_drop_unhealthy_target_entropy_-12/irl_proposed, walker2d/long_drop_unhealthy_target_entropy_-12_seed1/irl_proposed, walker2d/long_drop_unhealthy_target_entropy_-12_seed2/irl_proposed]
