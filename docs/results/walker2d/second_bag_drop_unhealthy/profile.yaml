description: "standard (400k env steps), IRL seed 0, Walker2d second bag, the shipped task file with robot.health.demos: drop (the 10 of 150 demos in which the walker falls are left out)"
base: standard
irl: {seed: 0}
sac: {threads: 1}
