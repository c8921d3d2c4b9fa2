# treward run status (irl_learner, treward learn)
state: done
message: "runs/ant_s6000/reward.yaml (28 terms)"
completed_iterations: 75
iterations: 75
verdict: does_not
verdict_summary: "does not do what the demos do: largest gap ankle_2 4.24 spreads (limit 2.00); next torso_vx 2.74, torso_qz 2.41; demos against demos 0.09"
updated: 2026-12-25T06:32:35Z
