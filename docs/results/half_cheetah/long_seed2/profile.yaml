description: "long (1e6 env steps), IRL seed 2"
base: long
irl: {seed: 2}
