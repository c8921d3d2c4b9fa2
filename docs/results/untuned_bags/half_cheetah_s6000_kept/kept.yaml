# treward: the iteration this run keeps (irl.keep: verdict). Its policy and the reward it trained on are
# policy.bin and reward.yaml; the last iteration's are named below
kept_iteration: 70
iterations: 75
rule: "verdict: of the iterations whose policy check does what the demos do, the nearest to their states (W1); when none does, the closest to passing"
check_episodes: 8
verdict: does
summary: does what the demos do (its base covers 0.93 x the demos' distance per episode (rootx_vel 5.21, the demos' 5.63); episodes 1000 steps, the demos' 1000; largest gap rooty 0.47 spreads)
length_ratio: 1
progress_ratio: 0.926740515
wasserstein: 0.4455840465
policy: policy.bin
reward: reward.yaml
last_policy: policy_last.bin
last_reward: reward_iter_075.yaml
