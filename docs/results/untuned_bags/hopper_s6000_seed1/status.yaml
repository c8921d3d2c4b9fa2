# treward run status (irl_learner, treward learn)
state: done
message: "hopper_s6000_noinduction_seed1/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.78 x the demos' distance per episode (rootx_vel 1.61, the demos' 2.39), below 0.80; largest gap rootx_vel 1.31 spreads; demos against demos 0.02"
updated: 2026-12-25T13:19:25Z
