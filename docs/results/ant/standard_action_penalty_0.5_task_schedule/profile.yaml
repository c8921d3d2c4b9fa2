description: "standard (400k env steps), IRL seed 0, Ant's task schedule (its task file), sac.action_penalty 0.5: a prior on the learner, not part of the reward"
base: standard
sac: {action_penalty: 0.5}
# Pinned on 2026-12-24 (ant block): config/tasks/ant.yaml, which a profile's top-level keys do not
# override, has since changed; this block keeps the settings the runs here used (settings.yaml).
tasks:
  ant: {induction: {every: 0, gap: expert_std}, sac: {action_penalty: 0.5}}
