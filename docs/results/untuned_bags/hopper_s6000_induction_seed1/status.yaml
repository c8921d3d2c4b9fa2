# treward run status (irl_learner, treward learn)
state: done
message: "hopper_s6000_default_seed1/reward.yaml (20 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.33 x the demos' distance per episode (rootx_vel 1.67, the demos' 2.39), below 0.80; its episodes last 404 steps, the demos' 866 (below 0.80 of them); largest gap rootx_vel 1.21 spreads; demos against demos 0.02"
updated: 2026-12-25T13:15:16Z
