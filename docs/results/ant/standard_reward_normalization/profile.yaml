description: "standard (400k), SAC trains on the learned reward divided by its std on the expert states"
base: standard
sac: {reward_normalization: expert_std}
# Pinned on 2026-12-24 (ant block): config/tasks/ant.yaml, which a profile's top-level keys do not
# override, has since changed; this block keeps the settings the runs here used (settings.yaml).
tasks:
  ant: {irl: {expert_reset_prob: 0.5}, sac: {action_penalty: 0, updates_per_transition: 0.5}}
