# treward: the iteration this run keeps (irl.keep: verdict). Its policy and the reward it trained on are
# policy.bin and reward.yaml; the last iteration's are named below
kept_iteration: 63
iterations: 75
rule: "verdict: of the iterations whose policy check does what the demos do, the nearest to their states (W1); when none does, the closest to passing"
check_episodes: 8
verdict: does
summary: does what the demos do (its base covers 1.05 x the demos' distance per episode (rootx_vel 2.15, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap thigh_joint 0.87 spreads)
length_ratio: 1.170686022
progress_ratio: 1.053900784
wasserstein: 0.274762106
policy: policy.bin
reward: reward.yaml
last_policy: policy_last.bin
last_reward: reward_iter_075.yaml
