description: "long (1e6 env steps), IRL seed 0, the shipped Walker2d bag and task file (robot.health.demos: drop), irl.expert_reset_prob 0 (every SAC episode starts from the reset pose); extends the 400k run of the same settings (walker2d/standard_drop_unhealthy_expert_reset_0, treward learn --resume --profile this)"
base: long
irl: {seed: 0, expert_reset_prob: 0}
sac: {threads: 1}
