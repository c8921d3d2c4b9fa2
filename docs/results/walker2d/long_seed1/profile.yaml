description: "long (1e6 env steps), IRL seed 1"
base: long
irl: {seed: 1}
