# treward run status (irl_learner, treward learn)
state: done
message: "runs/ant_s5000_L1/reward.yaml (28 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.37 x the demos' distance per episode (torso_vx+torso_vy 1.54, the demos' 4.36), below 0.80; largest gap torso_vx 2.06 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_2_vel 1.23, ankle_1 0.81; demos against demos 0.25"
updated: 2026-12-25T09:10:38Z
