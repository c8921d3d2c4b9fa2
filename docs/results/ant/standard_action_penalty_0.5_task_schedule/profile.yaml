description: "standard (400k env steps), IRL seed 0, Ant's task schedule (its task file), sac.action_penalty 0.5: a prior on the learner, not part of the reward"
base: standard
sac: {action_penalty: 0.5}
