description: "long (1e6 env steps), IRL seed 2, the shipped Walker2d bag and task file (robot.health.demos: drop), sac.target_entropy -12 (SAC's default -6 = -act_dim)"
base: long
irl: {seed: 2}
sac: {threads: 1, target_entropy: -12}
