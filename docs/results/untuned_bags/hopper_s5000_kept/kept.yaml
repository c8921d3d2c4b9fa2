# treward: the iteration this run keeps (irl.keep: verdict). Its policy and the reward it trained on are
# policy.bin and reward.yaml; the last iteration's are named below
kept_iteration: 48
iterations: 75
rule: "verdict: of the iterations whose policy check does what the demos do, the nearest to their states (W1); when none does, the closest to passing"
check_episodes: 8
verdict: does
summary: does what the demos do (its base covers 1.05 x the demos' distance per episode (rootx_vel 2.06, the demos' 2.40); episodes 1000 steps, the demos' 819; largest gap thigh_joint 1.02 spreads)
length_ratio: 1.220405175
progress_ratio: 1.047440017
wasserstein: 0.2788839426
policy: policy.bin
reward: reward.yaml
last_policy: policy_last.bin
last_reward: reward_iter_075.yaml
