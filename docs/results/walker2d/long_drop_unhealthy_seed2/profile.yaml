description: "long (1e6 env steps), IRL seed 2, the shipped Walker2d bag and task file with robot.health.demos: drop (the demos in which the walker falls are left out)"
base: long
irl: {seed: 2}
sac: {threads: 1}
