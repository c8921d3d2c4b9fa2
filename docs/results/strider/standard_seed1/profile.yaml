description: "standard (400k env steps), IRL seed 1"
base: standard
irl: {seed: 1}
