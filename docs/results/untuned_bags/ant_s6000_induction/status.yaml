# treward run status (irl_learner, treward learn)
state: done
message: "ant_s6000/reward.yaml (28 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: its base covers 0.23 x the demos' distance per episode (torso_vx+torso_vy 1.67, the demos' 4.48), below 0.80; its episodes last 553 steps, the demos' 914 (below 0.80 of them); largest gap ankle_2_vel 5.25 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_2 4.67, torso_qz 3.40; demos against demos 0.09"
updated: 2026-12-25T15:23:15Z
