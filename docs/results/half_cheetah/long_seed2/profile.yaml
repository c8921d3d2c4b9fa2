description: "long (1e6 env steps), IRL seed 2"
base: /work/main/config/profiles/long.yaml
irl: {seed: 2}
