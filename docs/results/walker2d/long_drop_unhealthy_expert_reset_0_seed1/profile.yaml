description: "long (1e6 env steps), IRL seed 1, the shipped Walker2d bag and task file (robot.health.demos: drop), irl.expert_reset_prob 0 (every SAC episode starts from the reset pose)"
base: long
irl: {seed: 1, expert_reset_prob: 0}
sac: {threads: 1}
