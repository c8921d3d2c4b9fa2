description: "standard budget (400k env steps) for the adversarial baselines: adversarial settings at the code's defaults"
base: standard
adversarial: {updates: 50}
# Pinned on 2026-12-24 (ant block): config/tasks/ant.yaml, which a profile's top-level keys do not
# override, has since changed; this block keeps the settings the runs here used (settings.yaml).
tasks:
  ant: {irl: {expert_reset_prob: 0.5}, sac: {action_penalty: 0, updates_per_transition: 0.5}}
