# treward: the iteration this run keeps (irl.keep: verdict). Its policy and the reward it trained on are
# policy.bin and reward.yaml; the last iteration's are named below
kept_iteration: 69
iterations: 75
rule: "verdict: of the iterations whose policy check does what the demos do, the nearest to their states (W1); when none does, the closest to passing"
check_episodes: 8
verdict: does
summary: does what the demos do (its base covers 0.97 x the demos' distance per episode (rootx_vel 2.30, the demos' 2.39); episodes 862 steps, the demos' 854; largest gap thigh_joint 0.31 spreads)
length_ratio: 1.008838679
progress_ratio: 0.9728824667
wasserstein: 0.2423256415
policy: policy.bin
reward: reward.yaml
last_policy: policy_last.bin
last_reward: reward_iter_075.yaml
