description: "long (1e6 env steps), IRL seed 0, Ant's shipped task file (induction every 5 from 10, trajectory gap; sac.action_penalty 8; one update per env step, no expert resets)"
base: long
irl: {seed: 0}
sac: {threads: 1}
