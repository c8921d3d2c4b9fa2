# treward run status (irl_learner, treward learn)
state: done
message: "runs/strider_reduced_s5000/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: largest gap front_knee 35.12 spreads (limit 2.00); next front_knee_vel 4.00, rootx_vel 0.86; demos against demos 0.03"
updated: 2026-12-25T04:39:27Z
