description: "standard (400k env steps), IRL seed 0, the shipped Walker2d bag and task file, Ant's SAC schedule (sac.updates_per_transition 1, irl.expert_reset_prob 0)"
base: standard
irl: {seed: 0, expert_reset_prob: 0}
sac: {updates_per_transition: 1, threads: 1}
