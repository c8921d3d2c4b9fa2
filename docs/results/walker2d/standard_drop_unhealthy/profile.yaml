description: "standard (400k env steps), IRL seed 0, the shipped Walker2d bag and task file (robot.health.demos: drop)"
base: standard
irl: {seed: 0}
sac: {threads: 1}
