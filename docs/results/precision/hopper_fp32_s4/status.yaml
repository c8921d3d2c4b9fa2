# treward run status (irl_learner, treward learn)
state: done
message: "hopper_fp32_s4/reward.yaml (20 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.61 x the demos' distance per episode (rootx_vel 1.55, the demos' 2.39), below 0.80; largest gap rootx_vel 1.40 spreads; demos against demos 0.03"
updated: 2026-12-25T13:07:15Z
