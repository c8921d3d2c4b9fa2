description: "standard (400k env steps), IRL seed 0"
base: /work/main/config/profiles/standard.yaml
irl: {seed: 0}
