# treward run status (irl_learner, treward learn)
state: done
message: "runs/ant_s7000/reward.yaml (28 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.00 x the demos' distance per episode (torso_vx+torso_vy 0.02, the demos' 4.39), below 0.80; largest gap torso_qz 6.40 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_3_vel 3.88, ankle_3 3.36; demos against demos 0.10"
updated: 2026-12-25T06:52:55Z
