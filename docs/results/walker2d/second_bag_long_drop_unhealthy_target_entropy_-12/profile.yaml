description: "long (1e6 env steps), IRL seed 0, Walker2d second bag (scripts/record_bag walker2d --seed 2000), the shipped task file (robot.health.demos: drop), sac.target_entropy -12 (SAC's default -6 = -act_dim)"
base: long
irl: {seed: 0}
sac: {threads: 1, target_entropy: -12}
