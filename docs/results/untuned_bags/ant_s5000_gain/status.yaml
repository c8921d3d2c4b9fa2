# treward run status (irl_learner, treward learn)
state: done
message: "runs/ant_s5000_gain/reward.yaml (28 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: largest gap ankle_2 4.87 spreads (limit 2.00); next ankle_3 4.40, ankle_3_vel 2.43; demos against demos 0.25"
updated: 2026-12-25T04:23:23Z
