# treward run status (irl_learner, treward learn)
state: done
message: "runs/hopper_s5000_seed1/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.56 x the demos' distance per episode (rootx_vel 1.23, the demos' 2.40), below 0.80; largest gap rootx_vel 1.91 spreads; demos against demos 0.05"
updated: 2026-12-25T07:28:27Z
