description: "standard (400k env steps), IRL seed 2"
base: standard
irl: {seed: 2}
