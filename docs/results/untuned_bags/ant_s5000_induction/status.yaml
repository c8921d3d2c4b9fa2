# treward run status (irl_learner, treward learn)
state: done
message: "runs/ant_s5000_L3/reward.yaml (28 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.26 x the demos' distance per episode (torso_vx+torso_vy 1.27, the demos' 4.36), below 0.80; largest gap ankle_2_vel 3.39 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_3 3.12, ankle_1 2.58; demos against demos 0.25"
updated: 2026-12-25T10:00:39Z
