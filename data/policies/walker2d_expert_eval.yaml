task: walker2d
env_steps: 850000
# the 850000-step checkpoint of the seed-1 1.5e6-step run (docs/data.md); evaluated with
# treward record-demo --task walker2d --policy data/policies/walker2d_expert.bin --episodes 30 --seed 900000
#     --non-expert-episodes 0 --tf-episodes 0 --actions deterministic --out /tmp/w.bag
eval_episodes: 30
return_mean: 4030.35
return_std: 38.362
returns: [4084.80, 4058.20, 4068.90, 3960.70, 4062.40, 4053.00, 3979.90, 4010.00, 4031.50, 4003.50, 3942.30, 4041.30, 4012.40, 4029.40, 4005.00, 4026.00, 4028.80, 3967.90, 4040.80, 3984.00, 4091.80, 4073.00, 4035.70, 4051.30, 4024.10, 4019.90, 4107.40, 4068.70, 4015.80, 4031.90]
