description: "standard (400k env steps), IRL seed 0, the shipped Walker2d bag and task file (robot.health.demos: drop), irl.expert_reset_prob 0 (every SAC episode starts from the reset pose)"
base: standard
irl: {seed: 0, expert_reset_prob: 0}
sac: {threads: 1}
