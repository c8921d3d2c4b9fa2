description: "standard (400k env steps), IRL seed 0"
base: standard
irl: {seed: 0}
