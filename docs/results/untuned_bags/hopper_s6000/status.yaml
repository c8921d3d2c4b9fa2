# treward run status (irl_learner, treward learn)
state: done
message: "runs/hopper_s6000/reward.yaml (12 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: largest gap leg_joint 2.03 spreads (limit 2.00); next thigh_joint 1.86, rootx_vel 1.15; demos against demos 0.02"
updated: 2026-12-25T04:40:40Z
