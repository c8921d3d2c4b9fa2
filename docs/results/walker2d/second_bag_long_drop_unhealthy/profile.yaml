description: "long (1e6 env steps), IRL seed 0, Walker2d second bag, the shipped task file with robot.health.demos: drop; extends the 400k run of the same settings (walker2d/second_bag_drop_unhealthy)"
base: long
irl: {seed: 0}
sac: {threads: 1}
