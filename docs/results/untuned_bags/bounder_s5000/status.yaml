# treward run status (irl_learner, treward learn)
state: done
message: "runs/bounder_s5000/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers -0.00 x the demos' distance per episode (rootx_vel -0.01, the demos' 4.00), below 0.80; largest gap rootx_vel 5.60 spreads, beyond 2.00: it moves otherwise than the demos; next front_right_knee 3.35, rootz 1.51; demos against demos 0.03"
updated: 2026-12-25T07:17:48Z
